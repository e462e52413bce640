// panelsim run [WORLD]: one intervention, reported phase by phase, with its logs and plots.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "mission/intervention.hpp"
#include "model/world.hpp"

namespace panelsim::cli {
namespace {

struct RunArgs {
  std::string world;
  std::string task = "both";
  std::uint64_t seed = 1;
  bool noVkc = false;
  std::string approach;
  std::string vision;
  std::string out = "panelsim-run";
  double timeLimit = 600.0;
  std::vector<std::string> sets;
};

nlohmann::json toJson(const mission::TrialResult& r, const RunArgs& a, const std::string& world) {
  nlohmann::json j;
  j["world"] = world;
  j["seed"] = r.seed;
  j["success"] = r.success();
  j["simulated_time_s"] = r.simulatedTime;
  j["visual_kinematic_controller"] = !a.noVkc;
  for (const auto& t : r.tasks) {
    j["tasks"].push_back({{"task", t.task}, {"success", t.success}, {"failed_phase", t.failedPhase}, {"reason", t.reason}, {"duration_s", t.duration}});
  }
  for (const auto& p : r.phases) {
    j["phases"].push_back({{"task", p.task}, {"phase", p.name}, {"start_s", p.start}, {"end_s", p.end}, {"ok", p.ok}, {"reason", p.reason}});
  }
  for (const auto& e : r.waypointErrors) {
    j["waypoint_errors"].push_back(
        {{"task", e.task}, {"waypoint", e.waypoint}, {"believed_error_m", e.believedError}, {"target_error_m", e.targetError}});
  }
  return j;
}

void printReport(const mission::TrialResult& r) {
  std::printf("%-8s %-26s %8s %8s  %s\n", "task", "phase", "start s", "end s", "outcome");
  for (const auto& p : r.phases) std::printf("%-8s %-26s %8.2f %8.2f  %s%s\n", p.task.c_str(), p.name.c_str(), p.start, p.end, p.ok ? "ok" : "FAILED: ", p.reason.c_str());
  std::printf("\nend-effector at the waypoints (true minus believed, true minus target):\n");
  for (const auto& e : r.waypointErrors)
    std::printf("  %-8s %-18s %6.1f mm  %6.1f mm\n", e.task.c_str(), e.waypoint.c_str(), 1000.0 * e.believedError, 1000.0 * e.targetError);
  std::printf("\n");
  for (const auto& t : r.tasks) {
    std::printf("%-8s %s in %.1f s%s%s\n", t.task.c_str(), t.success ? "SUCCEEDED" : "FAILED", t.duration,
                t.success ? "" : (" at " + t.failedPhase + ": ").c_str(), t.success ? "" : t.reason.c_str());
  }
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run the intervention: the arm opens and closes the valve and/or unplugs and plugs the\n"
                                        "hot-stab, as the seed paper's flow chart does, and the referee judges it from the truth.\n"
                                        "Prints the phases, writes DIR/trial.json, DIR/timeseries.csv and the plots\n"
                                        "DIR/joints_valve.png and DIR/joints_hotstab.png. Exit 0 on success, 1 when a task fails.");
  cmd->add_option("world", a->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--task", a->task, "valve, hotstab or both (valve first)")->check(CLI::IsMember({"valve", "hotstab", "both"}));
  addSeedOption(cmd, a->seed, "Trial seed: every noise source derives its stream from it");
  cmd->add_flag("--no-vkc", a->noVkc, "Switch the visual kinematic controller off: the joints are the encoders' readings");
  cmd->add_option("--approach", a->approach, "planned (OMPL path on the estimated scene) or direct (Cartesian servo); default: the world's")
      ->check(CLI::IsMember({"planned", "direct"}));
  cmd->add_option("--vision", a->vision, "image, corners or ideal; default: the world's vision.mode")->check(CLI::IsMember({"image", "corners", "ideal"}));
  cmd->add_option("--time-limit", a->timeLimit, "Simulated seconds before the trial is stopped")->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out, "Output folder (default: panelsim-run)");
  addSetOption(cmd, a->sets);
  cmd->callback([a] {
    std::vector<model::Override> overrides = parseSets(a->sets);
    if (a->noVkc) overrides.emplace_back("controller.visual_kinematic_controller", "false");
    if (!a->approach.empty()) overrides.emplace_back("controller.approach", a->approach);
    if (!a->vision.empty()) overrides.emplace_back("vision.mode", a->vision);
    const auto file = worldPath(a->world);
    const auto world = model::loadWorld(file, dataDir(), overrides);
    const std::vector<model::Task> tasks = tasksOf(a->task);
    std::filesystem::create_directories(a->out);

    mission::InterventionOptions options;
    options.timeLimit = a->timeLimit;
    options.record = true;
    options.onPhase = [](const mission::PhaseRecord& p) {
      std::fprintf(stderr, "[%7.2f s] %-8s %-26s %s%s\n", p.end, p.task.c_str(), p.name.c_str(), p.ok ? "ok" : "FAILED: ", p.reason.c_str());
    };
    std::fprintf(stderr, "panelsim run: %s, %s, seed %llu\n", file.c_str(), a->task.c_str(), static_cast<unsigned long long>(a->seed));
    const mission::Intervention run = mission::runIntervention(world, tasks, a->seed, options);
    printReport(run.result);
    const std::filesystem::path out(a->out);
    std::ofstream(out / "trial.json") << toJson(run.result, *a, file.string()).dump(2) << "\n";
    sim::writeTimeseries(out / "timeseries.csv", world->arm, run.timeseries);
    const std::string plot = "/usr/bin/python3 '" + (dataDir() / "scripts" / "plot_run.py").string() + "' '" + out.string() + "' >/dev/null";
    if (std::system(plot.c_str()) != 0) std::fprintf(stderr, "panelsim: warning: no plots (is python3-matplotlib installed?)\n");
    std::printf("\nwrote %s/trial.json, timeseries.csv, joints_*.png\n", out.c_str());
    if (!run.result.success()) throw ExitStatus{1};
  });
}

}  // namespace panelsim::cli
