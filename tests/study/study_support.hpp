#pragma once
// Study files written by the tests, and a stand-in trial: the runner and the summary are tested
// without the intervention (which has tests of its own), on a function of the seed and factors.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "trial/trial_result.hpp"
#include "model/world.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

inline std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("panelsim_study_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path writeStudy(const std::filesystem::path& dir, const std::string& body) {
  const auto file = dir / "study.yaml";
  std::ofstream(file) << "world: " << (sourceDir() / "worlds" / "tank.yaml").string() << "\n" << body;
  return file;
}

// Succeeds unless the valve's breakaway torque is above 0.8 or the seed says otherwise; its
// numbers depend on the world and the seed only, like a real trial's.
inline trial::TrialResult standInTrial(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                                         double) {
  trial::TrialResult r;
  r.seed = seed;
  for (const model::Task task : tasks) {
    trial::TaskOutcome t;
    t.task = model::taskName(task);
    t.success = world->spec.panel.valve.breakawayTorque <= 0.8 && seed % 5 != 0;
    if (!t.success) {
      t.failedPhase = "turn_right";
      t.reason = "valve did not open, wrist current 1.4 A, limit reached";
    }
    t.duration = 10.0 + static_cast<double>(seed % 1000) / 100.0;
    r.tasks.push_back(t);
    r.waypointErrors.push_back({t.task, "manipulation", 0.0, static_cast<double>(seed % 97) / 1e4, static_cast<double>(seed % 89) / 1e4});
  }
  r.simulatedTime = 25.0;
  return r;
}

}  // namespace panelsim::test
