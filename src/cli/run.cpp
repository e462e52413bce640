// panelsim run [WORLD]: one intervention, reported phase by phase, with its logs, plots and replay;
// or, with --from STUDY_DIR --trial N, a trial of a study run again exactly as the study ran it.
#include <algorithm>
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/study_trial.hpp"
#include "cli/trial_run.hpp"
#include "core/error.hpp"
#include "trial/flow.hpp"

namespace panelsim::cli {
namespace {

struct RunArgs {
  std::string world;
  std::string task = "both";
  std::uint64_t seed = 1;
  bool noVkc = false;
  std::string approach;
  std::string vision;
  std::string flow = "project";
  std::string out = "panelsim-run";
  double timeLimit = 600.0;
  std::vector<std::string> sets;
  bool noReplay = false;
  std::string from;
  std::uint64_t trial = 0;
};

void printReport(const trial::TrialResult& r) {
  std::printf("%-8s %-26s %8s %8s  %s\n", "task", "phase", "start s", "end s", "outcome");
  for (const auto& p : r.phases) std::printf("%-8s %-26s %8.2f %8.2f  %s%s\n", p.task.c_str(), p.name.c_str(), p.start, p.end, p.ok ? "ok" : "FAILED: ", p.reason.c_str());
  std::printf("\nend-effector at the waypoints (true minus believed, true minus target):\n");
  for (const auto& e : r.waypointErrors)
    std::printf("  %-8s %-18s %6.1f mm  %6.1f mm\n", e.task.c_str(), e.waypoint.c_str(), 1000.0 * e.believedError, 1000.0 * e.targetError);
  std::printf("\n");
  for (const auto& t : r.tasks) {
    std::printf("%-8s %s in %.1f s%s%s\n", t.task.c_str(), t.success ? "SUCCEEDED" : "FAILED", t.duration,
                t.success ? "" : (" at " + t.failedPhase + ": ").c_str(), t.success ? "" : t.reason.c_str());
    if (t.task == "hotstab") std::printf("%-8s peak insertion force %.1f N\n", "", t.peakInsertionForce);
  }
}

void printWritten(const std::string& out, const std::vector<std::string>& written) {
  std::printf("\nwrote %s/", out.c_str());
  for (std::size_t i = 0; i < written.size(); ++i) std::printf("%s%s", i ? ", " : "", written[i].c_str());
  std::printf("\n");
}

// run --from: the study's trial, its outputs, and the check that it came out as the study's row.
void runStudyTrial(const RunArgs& a) {
  const StudyTrial t = loadStudyTrial(a.from, a.trial);
  TrialRun run;
  try {
    run = runTrial(t.setup, a.out, "panelsim run: trial " + std::to_string(t.index) + " of " + t.dir.string() + " (" + t.spec.file.string() +
                                ", seed " + std::to_string(t.setup.seed) + ")");
  } catch (const std::exception& e) {
    // The study recorded a trial that threw as a row with status error: so is this one. A trial
    // the study ran to its end that throws here fails with its own message.
    const auto status = std::find(t.header.begin(), t.header.end(), "status") - t.header.begin();
    if (t.row[static_cast<std::size_t>(status)] != "error") throw;
    checkReproduced(t, studyEntry(t, nullptr, e.what(), 0.0));
    std::printf("trial %llu reproduced: error: %s\n", static_cast<unsigned long long>(t.index), e.what());
    throw ExitStatus{1};
  }
  run.trial["study"] = studyEntry(t, &run.intervention.result, "", run.wallTime);
  printReport(run.intervention.result);
  printWritten(a.out, writeRunFolder(a.out, run, {true, !a.noReplay}));
  checkReproduced(t, run.trial["study"]);
  std::printf("trial %llu reproduced: its row matches %s/trials.csv field for field (wall time aside)\n", static_cast<unsigned long long>(t.index),
              t.dir.c_str());
  if (!run.intervention.result.success()) throw ExitStatus{1};
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run the intervention: the arm opens and closes the valve and/or unplugs and plugs the\n"
                                        "hot-stab, as the seed paper's flow chart does, and the referee judges it from the truth.\n"
                                        "Prints the phases, writes DIR/trial.json, DIR/timeseries.csv, the plots\n"
                                        "DIR/joints_valve.png and DIR/joints_hotstab.png, and the 3D replay DIR/replay.html.\n"
                                        "With --from STUDY_DIR --trial N: trial N of that study, exactly as the study ran it.\n"
                                        "Exit 0 on success, 1 when a task fails.");
  auto* world = cmd->add_option("world", a->world, "World file (YAML); default: worlds/tank.yaml");
  auto* task = cmd->add_option("--task", a->task, "valve, hotstab or both (valve first)")->check(CLI::IsMember({"valve", "hotstab", "both"}));
  auto* seed = addSeedOption(cmd, a->seed, "Trial seed: every noise source derives its stream from it");
  auto* noVkc = cmd->add_flag("--no-vkc", a->noVkc, "Switch the visual kinematic controller off: the joints are the encoders' readings");
  auto* approach = cmd->add_option("--approach", a->approach, "planned (OMPL path on the estimated scene) or direct (Cartesian servo); default: the world's")
                       ->check(CLI::IsMember({"planned", "direct"}));
  auto* flow = addFlowOption(cmd, a->flow);
  auto* vision = cmd->add_option("--vision", a->vision, "image, corners or ideal; default: the world's vision.mode")->check(CLI::IsMember({"image", "corners", "ideal"}));
  auto* limit = cmd->add_option("--time-limit", a->timeLimit, "Simulated seconds before the trial is stopped")->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out, "Output folder (default: panelsim-run)");
  addSetOption(cmd, a->sets);
  cmd->add_flag("--no-replay", a->noReplay, "Do not write DIR/replay.html");
  auto* from = cmd->add_option("--from", a->from, "A study's output folder: run one of its trials as the study ran it (with --trial)")
                   ->check(CLI::ExistingDirectory);
  auto* trial = cmd->add_option("--trial", a->trial, "The index of the study's trial to run (with --from)")->check(CLI::NonNegativeNumber);
  from->needs(trial);
  trial->needs(from);
  // The study decides all of these for its trial.
  for (CLI::Option* o : {world, task, seed, noVkc, approach, flow, vision, limit}) from->excludes(o);
  from->excludes("--set");
  cmd->callback([a] {
    if (!a->from.empty()) return runStudyTrial(*a);
    TrialSetup setup;
    setup.overrides = trial::flowOverrides(a->flow);  // first: --set and the options below win over it
    for (const auto& o : parseSets(a->sets)) setup.overrides.push_back(o);
    if (a->noVkc) setup.overrides.emplace_back("controller.visual_kinematic_controller", "false");
    if (!a->approach.empty()) setup.overrides.emplace_back("controller.approach", a->approach);
    if (!a->vision.empty()) setup.overrides.emplace_back("vision.mode", a->vision);
    setup.flow = a->flow;
    setup.world = worldPath(a->world);
    setup.tasks = tasksOf(a->task);
    setup.seed = a->seed;
    setup.timeLimit = a->timeLimit;
    const TrialRun run = runTrial(setup, a->out, "panelsim run: " + setup.world.string() + ", " + a->task + ", seed " + std::to_string(a->seed));
    printReport(run.intervention.result);
    printWritten(a->out, writeRunFolder(a->out, run, {true, !a->noReplay}));
    if (!run.intervention.result.success()) throw ExitStatus{1};
  });
}

}  // namespace panelsim::cli
