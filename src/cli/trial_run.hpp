#pragma once
// One intervention as `panelsim run` does it, and the run folder it writes: trial.json,
// timeseries.csv, the plots and replay.html. `run`, `run --from` and `report --replays` share it.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trial/intervention.hpp"
#include "model/world.hpp"

namespace panelsim::cli {

// What decides a trial: the world with its overrides, the tasks, the seed and the time limit.
struct TrialSetup {
  std::filesystem::path world;
  std::vector<model::Override> overrides;
  std::vector<model::Task> tasks;
  std::uint64_t seed = 1;
  double timeLimit = 600.0;
  std::string flow = "project";  // --flow, for trial.json (its keys are among the overrides)
};

struct TrialRun {
  std::shared_ptr<const model::World> world;
  trial::Intervention intervention;
  double wallTime = 0.0;   // s, loading the world and running the trial
  nlohmann::json trial;    // what trial.json holds
};

// Loads the world, makes the output folder `out` (so that one that cannot be made fails before
// the trial, and bad input leaves nothing behind) and runs the trial, recording its timeseries.
// With a `banner`, prints it once the world has loaded, then each phase as it ends, on stderr.
// Bad input throws core::InputError.
TrialRun runTrial(const TrialSetup& setup, const std::filesystem::path& out, const std::string& banner = "");

struct RunFolderOptions {
  bool plots = true;
  bool replay = true;
};

// Writes trial.json, timeseries.csv and, as asked, the plots and replay.html into `dir` (made if
// needed). Without python3-matplotlib or three.js a warning says what is missing, and the rest is
// written. Returns the names written.
std::vector<std::string> writeRunFolder(const std::filesystem::path& dir, const TrialRun& run, const RunFolderOptions& options);

// The trial a run folder holds, for `panelsim replay`: its trial.json (where a missing or broken
// one is an InputError) and the world it names, loaded with its overrides.
struct RunFolder {
  nlohmann::json trial;
  std::shared_ptr<const model::World> world;
};
RunFolder readRunFolder(const std::filesystem::path& dir);

}  // namespace panelsim::cli
