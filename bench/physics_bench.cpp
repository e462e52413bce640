// One physics step of the docked scene (../shared/FACTS.md measured ≈ 34 µs for a similar probe;
// issue 13's target ≤ 15 µs). Run: build/bench/physics_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/ik.hpp"
#include "model/world.hpp"
#include "physics/physics_world.hpp"

using namespace panelsim;

namespace {

// `solverIterations` > 0 replaces the world's physics.solver_iterations.
std::shared_ptr<const model::World> world(const std::string& file, int solverIterations = 0) {
  std::vector<model::Override> overrides;
  if (solverIterations > 0) overrides.emplace_back("physics.solver_iterations", std::to_string(solverIterations));
  return model::loadWorld(std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / file, PANELSIM_SOURCE_DIR, overrides);
}

model::Commands hold(const model::World& w, double gripper) {
  model::Commands c;
  c.jointVelocity = model::JointVector::Zero(w.arm.dof());
  c.gripper = gripper;
  return c;
}

// The tool at the valve's manipulation waypoint, the T-bar across the half-open jaws.
model::JointVector atValve(const model::World& w) {
  const core::Pose bMo = w.bMo(model::Task::Valve);
  core::Mat3 R;
  R << -bMo.linear().col(1), bMo.linear().col(0), bMo.linear().col(2);
  const double offset = w.task(model::Task::Valve).waypointOffset("manipulation");
  return model::solvePoseIk(w.arm, core::poseFromRt(R, w.waypointInBase(model::Task::Valve, offset)), w.initialArmPosture(model::Task::Valve),
                            &*w.robot->analyticIk)
      .q;
}

// The arm holding still at the valve's initial posture (no contacts): arm, dock, current.
// Solved with the world's iterations, and with one: the step's cost without the solver's
// iterations, below which no iteration count or early exit can take it (DEVELOPERS.md).
void BM_StepDockedArmFree(benchmark::State& state, int solverIterations) {
  const auto w = world("harbour.yaml", solverIterations);
  physics::PhysicsWorld physics(w, 1);
  physics.placeArm(w->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(hold(*w, 0.5));
  physics.step(200);
  for (auto _ : state) physics.step();
  state.counters["sim_s_per_s"] = benchmark::Counter(physics.timeStep() * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_StepDockedArmFree, world_iterations, 0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StepDockedArmFree, one_iteration, 1)->Unit(benchmark::kMicrosecond);

// The jaws turning the valve in the docked harbour: the contact-heavy case.
void BM_StepDockedTurningValve(benchmark::State& state) {
  const auto w = world("harbour.yaml");
  physics::PhysicsWorld physics(w, 1);
  physics.placeArm(atValve(*w), w->spec.controller.valveGripper * w->spec.arm.jawOpenAngle);
  model::Commands c = hold(*w, w->spec.controller.valveGripper);
  c.jointVelocity[3] = w->spec.controller.wristVelocity;
  physics.setCommands(c);
  physics.step(600);  // through the jaws' play, into contact with the T-bar
  long steps = 0;
  for (auto _ : state) {
    physics.step();
    // Turn back and forth between the stops, so the contacts never end.
    if (++steps % 2000 == 0) {
      c.jointVelocity[3] = -c.jointVelocity[3];
      physics.setCommands(c);
    }
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(physics.timeStep() * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepDockedTurningValve)->Unit(benchmark::kMicrosecond);

// The fixed tank, arm still: the cheapest scene, with the world's iterations and with one.
void BM_StepFixedArmFree(benchmark::State& state, int solverIterations) {
  const auto w = world("tank.yaml", solverIterations);
  physics::PhysicsWorld physics(w, 1);
  physics.placeArm(w->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(hold(*w, 0.5));
  physics.step(200);
  for (auto _ : state) physics.step();
}
BENCHMARK_CAPTURE(BM_StepFixedArmFree, world_iterations, 0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StepFixedArmFree, one_iteration, 1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
