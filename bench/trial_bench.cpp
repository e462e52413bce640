// Whole trials of the intervention: simulated seconds per wall second, per vision mode; and the
// valve trial stepped tick by tick (trial::Trial::step, two hand-overs between the caller's thread
// and the robot's per tick) against run to its end in one go, on the same seeds.
//   build/bench/trial_bench
// Issue targets (valve trial on tank.yaml, one core): corners >= 50, image >= 10.
#include <benchmark/benchmark.h>

#include <chrono>

#include "model/world.hpp"
#include "trial/intervention.hpp"

// Not `using namespace panelsim`: its namespace trial would clash with the benchmark's name.
namespace model = panelsim::model;

namespace {

void trial(benchmark::State& state, const char* mode, std::vector<model::Task> tasks, bool stepped = false) {
  const std::string root = PANELSIM_SOURCE_DIR;
  const auto world = model::loadWorld(root + "/worlds/tank.yaml", root, {{"vision.mode", mode}});
  double simulated = 0.0, wall = 0.0;
  std::uint64_t seed = 1;
  int failures = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    panelsim::trial::TrialResult result;
    if (stepped) {
      panelsim::trial::Trial t(world, tasks, seed++);
      while (t.step()) {
      }
      result = t.result();
    } else {
      result = panelsim::trial::runIntervention(world, tasks, seed++).result;
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += result.simulatedTime;
    failures += !result.success();
  }
  state.counters["sim_s_per_wall_s"] = simulated / wall;
  state.counters["sim_s_per_trial"] = simulated / state.iterations();
  state.counters["failed_trials"] = failures;
}

}  // namespace

BENCHMARK_CAPTURE(trial, valve_corners, "corners", {model::Task::Valve})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(trial, valve_corners_stepped, "corners", {model::Task::Valve}, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(trial, valve_image, "image", {model::Task::Valve})->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(trial, valve_ideal, "ideal", {model::Task::Valve})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(trial, both_corners, "corners", {model::Task::Valve, model::Task::HotStab})->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
