// Kinematics costs: what every controller tick and every planning check pays.
//   build/bench/model_bench
#include <benchmark/benchmark.h>

#include "core/random.hpp"
#include "model/analytic_ik.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"

using namespace panelsim;

namespace {
const model::ArmModel& arm() {
  static const model::ArmModel a = model::loadArmModel(std::string(PANELSIM_SOURCE_DIR) + "/worlds/robots/arm5e.urdf", "kinematic_base", "end_effector");
  return a;
}
std::vector<model::JointVector> samples(int n) {
  core::RandomStream rng(1, "bench");
  std::vector<model::JointVector> out;
  for (int i = 0; i < n; ++i) {
    model::JointVector q(4);
    for (int k = 0; k < 4; ++k) q[k] = rng.uniform(arm().armJoint(k).lower, arm().armJoint(k).upper);
    out.push_back(q);
  }
  return out;
}
}  // namespace

static void TipPose(benchmark::State& state) {
  const auto qs = samples(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model::tipPose(arm(), qs[i++ & 1023]));
}
BENCHMARK(TipPose);

static void AllLinkPoses(benchmark::State& state) {
  const auto qs = samples(1024);
  std::vector<core::Pose> poses;
  std::size_t i = 0;
  for (auto _ : state) {
    model::linkPoses(arm(), qs[i++ & 1023], 0.3, poses);
    benchmark::DoNotOptimize(poses.data());
  }
}
BENCHMARK(AllLinkPoses);

static void Jacobian(benchmark::State& state) {
  const auto qs = samples(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model::tipJacobian(arm(), qs[i++ & 1023]));
}
BENCHMARK(Jacobian);

static void AnalyticIk(benchmark::State& state) {
  const auto qs = samples(1024);
  const auto ik = model::SlewPlanarIk::fromModel(arm());
  std::vector<core::Vec3> targets;
  for (const auto& q : qs) targets.push_back(model::tipPose(arm(), q).translation());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ik->solve(targets[i++ & 1023], 0.0));
}
BENCHMARK(AnalyticIk);

static void NumericPositionIk(benchmark::State& state) {
  const auto qs = samples(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = qs[i++ & 1023];
    const core::Vec3 p = model::tipPose(arm(), q).translation();
    benchmark::DoNotOptimize(model::solvePositionIkNumeric(arm(), p, q[3], q + model::JointVector::Constant(4, 0.05)));
  }
}
BENCHMARK(NumericPositionIk);

// q = IK(bMe) as the visual kinematic controller calls it at every detection.
static void PoseIkAnalytic(benchmark::State& state) {
  const auto qs = samples(1024);
  const auto ik = model::SlewPlanarIk::fromModel(arm());
  std::vector<core::Pose> targets;
  for (const auto& q : qs) targets.push_back(model::tipPose(arm(), q));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(model::solvePoseIk(arm(), targets[k], qs[k], &*ik));
  }
}
BENCHMARK(PoseIkAnalytic);

BENCHMARK_MAIN();
