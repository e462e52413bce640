// What replay.html costs a run: a both-task trial on tank.yaml (recorded, as `panelsim run`
// records it) against writing its replay page (the data encoded, three.js and the page's code
// inlined, the file written).
//   build/bench/replay_bench
// Issue target: writing the replay adds at most 5% to a both-task run's wall time
// (`replay_percent_of_trial`; the trial alone is the denominator, leaving out the world's loading
// and the plots, which `panelsim run` also spends time on, so the real share is smaller).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "trial/intervention.hpp"
#include "model/world.hpp"
#include "replay/page.hpp"

using namespace panelsim;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void replayOfABothTaskRun(benchmark::State& state) {
  const std::string root = PANELSIM_SOURCE_DIR;
  const auto world = model::loadWorld(root + "/worlds/tank.yaml", root);
  trial::InterventionOptions options;
  options.record = true;
  auto start = Clock::now();
  const trial::Intervention run = trial::runIntervention(world, {model::Task::Valve, model::Task::HotStab}, 1, options);
  const double trial = since(start);
  nlohmann::json trialJson = {{"seed", 1}, {"success", run.result.success()}, {"tasks", nlohmann::json::array()},
                              {"phases", nlohmann::json::array()}, {"contacts", nlohmann::json::array()}};
  for (const auto& p : run.result.phases)
    trialJson["phases"].push_back({{"task", p.task}, {"phase", p.name}, {"start_s", p.start}, {"end_s", p.end}, {"ok", p.ok}, {"reason", p.reason}});
  const auto file = std::filesystem::temp_directory_path() / "panelsim_replay_bench.html";
  double first = -1.0, total = 0.0;
  for (auto _ : state) {
    start = Clock::now();
    replay::writeReplayPage(file, root, *world, trialJson, run.timeseries);
    const double s = since(start);
    if (first < 0) first = s;  // reads the page's sources, which later calls have cached
    total += s;
  }
  state.counters["trial_s"] = trial;
  state.counters["frames"] = static_cast<double>(run.timeseries.size());
  state.counters["page_MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  state.counters["first_write_ms"] = 1000.0 * first;
  state.counters["write_ms"] = 1000.0 * total / static_cast<double>(state.iterations());
  state.counters["replay_percent_of_trial"] = 100.0 * first / trial;
  std::filesystem::remove(file);
}

}  // namespace

BENCHMARK(replayOfABothTaskRun)->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
