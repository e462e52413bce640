#include "cli/trial_run.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "replay/page.hpp"

namespace panelsim::cli {
namespace {

nlohmann::json poseJson(const core::Pose& M) {
  const core::Vec3 t = M.translation(), rpy = core::rpyFromRotation(M.linear());
  return {{"xyz", {t.x(), t.y(), t.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}};
}

nlohmann::json toJson(const trial::TrialResult& r, const TrialSetup& setup, const model::World& world) {
  nlohmann::json j;
  j["world"] = setup.world.string();
  j["overrides"] = nlohmann::json::array();
  for (const auto& [key, value] : setup.overrides) j["overrides"].push_back(key + "=" + value);
  j["time_limit_s"] = setup.timeLimit;
  j["seed"] = r.seed;
  j["success"] = r.success();
  j["simulated_time_s"] = r.simulatedTime;
  j["visual_kinematic_controller"] = world.robot->controller.visualKinematicController;
  j["flow"] = setup.flow;
  j["sensors"] = world.spec.sensors == model::SensorsMode::Ideal ? "ideal" : "realistic";
  // Each device on the panel as drawn (what the robot believes) and as it truly is.
  j["devices"] = nlohmann::json::array();
  for (const model::Task t : setup.tasks) {
    j["devices"].push_back({{"task", model::taskName(t)}, {"nominal_pMo", poseJson(world.robot->pMo(t))}, {"true_pMo", poseJson(world.pMo(t))}});
  }
  j["object_beliefs"] = nlohmann::json::array();
  for (const auto& b : r.objectBeliefs) j["object_beliefs"].push_back({{"task", b.task}, {"time_s", b.time}, {"bMo", poseJson(b.bMo)}});
  j["tasks"] = nlohmann::json::array();
  for (const auto& t : r.tasks) {
    j["tasks"].push_back({{"task", t.task}, {"success", t.success}, {"failed_phase", t.failedPhase}, {"reason", t.reason}, {"duration_s", t.duration}});
    if (t.task == "hotstab") j["tasks"].back()["insertion_force_n"] = t.peakInsertionForce;
  }
  j["phases"] = nlohmann::json::array();
  for (const auto& p : r.phases) {
    j["phases"].push_back({{"task", p.task}, {"phase", p.name}, {"start_s", p.start}, {"end_s", p.end}, {"ok", p.ok}, {"reason", p.reason}});
  }
  j["waypoint_errors"] = nlohmann::json::array();
  for (const auto& e : r.waypointErrors) {
    j["waypoint_errors"].push_back(
        {{"task", e.task}, {"waypoint", e.waypoint}, {"time_s", e.time}, {"believed_error_m", e.believedError}, {"target_error_m", e.targetError}});
  }
  j["contacts"] = nlohmann::json::array();
  for (const auto& c : r.contacts) {
    j["contacts"].push_back({{"time_s", c.time}, {"pair", c.pair}, {"point_m", {c.wPoint.x(), c.wPoint.y(), c.wPoint.z()}}});
  }
  return j;
}

}  // namespace

TrialRun runTrial(const TrialSetup& setup, const std::filesystem::path& out, const std::string& banner) {
  const auto start = std::chrono::steady_clock::now();
  TrialRun run;
  run.world = model::loadWorld(setup.world, dataDir(), setup.overrides);
  for (const model::Task task : setup.tasks) run.world->robot->initialArmPosture(task);  // another arm's world may lack it: the key
  std::filesystem::create_directories(out);
  trial::InterventionOptions options;
  options.timeLimit = setup.timeLimit;
  options.record = true;
  if (!banner.empty()) {
    std::fprintf(stderr, "%s\n", banner.c_str());
    options.onPhase = [](const mission::PhaseRecord& p) {
      std::fprintf(stderr, "[%7.2f s] %-8s %-26s %s%s\n", p.end, p.task.c_str(), p.name.c_str(), p.ok ? "ok" : "FAILED: ", p.reason.c_str());
    };
  }
  run.intervention = trial::runIntervention(run.world, setup.tasks, setup.seed, options);
  run.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.trial = toJson(run.intervention.result, setup, *run.world);
  return run;
}

std::vector<std::string> writeRunFolder(const std::filesystem::path& dir, const TrialRun& run, const RunFolderOptions& options) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written{"trial.json", "timeseries.csv"};
  std::ofstream(dir / "trial.json") << run.trial.dump(2) << "\n";
  sim::writeTimeseries(dir / "timeseries.csv", run.world->arm, run.intervention.timeseries);
  if (options.plots) {
    const std::string plot = "/usr/bin/python3 '" + (dataDir() / "scripts" / "plot_run.py").string() + "' '" + dir.string() + "' >/dev/null";
    if (std::system(plot.c_str()) == 0) written.push_back("joints_*.png");
    else std::fprintf(stderr, "panelsim: warning: no plots (is python3-matplotlib installed?)\n");
  }
  if (options.replay) {
    try {
      replay::writeReplayPage(dir / "replay.html", dataDir(), *run.world, run.trial, run.intervention.timeseries);
      written.push_back("replay.html");
    } catch (const core::InputError& e) {
      // three.js not installed: the run's results stand without their picture.
      std::fprintf(stderr, "panelsim: warning: no replay.html: %s\n", e.what());
    }
  }
  return written;
}

RunFolder readRunFolder(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "trial.json";
  std::ifstream in(file);
  if (!in) throw core::InputError({file.string(), 0}, "", "missing: not a `panelsim run` folder");
  RunFolder folder;
  TrialSetup setup;
  try {
    folder.trial = nlohmann::json::parse(in);
    setup.world = folder.trial.at("world").get<std::string>();
    for (const auto& o : folder.trial.at("overrides")) {
      const std::string text = o.get<std::string>();
      const auto equals = text.find('=');
      if (equals == std::string::npos) throw core::InputError({file.string(), 0}, "overrides", "'" + text + "' is not KEY=VALUE");
      setup.overrides.emplace_back(text.substr(0, equals), text.substr(equals + 1));
    }
    for (const char* key : {"tasks", "phases", "contacts", "waypoint_errors"}) folder.trial.at(key);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError({file.string(), 0}, "", std::string("not a trial.json of this panelsim: ") + e.what());
  }
  folder.world = model::loadWorld(setup.world, dataDir(), setup.overrides);
  return folder;
}

}  // namespace panelsim::cli
