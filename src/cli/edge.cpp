// panelsim edge STUDY.yaml --factor KEY --success 0.9: where one factor takes a task's success
// across a level, by a sequential design on the study runner.
#include <cstdio>
#include <thread>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "study/edge_report.hpp"

namespace panelsim::cli {

void addEdgeCommand(CLI::App& app) {
  auto request = std::make_shared<study::EdgeRequest>();
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("panelsim-edge");
  auto threads = std::make_shared<int>(0);
  auto resume = std::make_shared<bool>(false);
  auto seed = std::make_shared<std::uint64_t>(0);
  auto width = std::make_shared<double>(0.0);
  auto* cmd = app.add_subcommand(
      "edge",
      "Find the value of one study factor at which a task's success crosses a level (--success), with a 95%\n"
      "interval, by a sequential design: batches of trials placed where they most lower the crossing's variance, each\n"
      "batch decided from the finished ones alone, every trial a process of its own seeded from (study seed, trial\n"
      "index), the other factors sampled as the study says. The same for any --threads; --resume goes on with\n"
      "an interrupted run. Writes OUT/trials.csv, study.json, edge.json, edge.md and edge.png.");
  cmd->add_option("study", *file, "Study file (YAML)")->required();
  cmd->add_option("--factor", request->factor, "The study factor searched (its key path)")->required();
  cmd->add_option("--success", request->level, "The success level whose crossing is sought, in (0, 1)")->required();
  cmd->add_option("--task", request->task, "Whose success: valve, hotstab or both (default: the study's tasks)");
  cmd->add_option("--trials", request->trials, "Trials in all (default 36); with --width, the most");
  auto* widthOption = cmd->add_option("--width", *width,
                                      "Stop after the first batch whose 95% interval is at most this wide (in the factor's unit; degrees for an "
                                      "angle searched in degrees): how many trials reach a width");
  cmd->add_option("--batch", request->batch, "Trials per batch (default 6)");
  cmd->add_option("--range", request->range, "lo:hi to search (default: the factor's range in the study; angles as 10deg)");
  auto* seedOption = addSeedOption(cmd, *seed, "Study seed instead of the study file's (a repetition)");
  cmd->add_flag("--grid", request->grid, "A fixed grid of 6 values over the range instead of the sequential design (to compare)");
  cmd->add_option("--threads", *threads, "Trials at once (default: all cores)")->check(CLI::PositiveNumber);
  cmd->add_option("--out", *out, "Output folder (default panelsim-edge)");
  cmd->add_flag("--resume", *resume, "Go on with an interrupted edge run in OUT");
  cmd->callback([=] {
    if (seedOption->count()) request->seed = *seed;
    if (widthOption->count()) request->width = *width;
    const study::StudySpec spec = study::loadStudy(*file, dataDir());
    const study::EdgePlan plan = study::planEdge(spec, *request, dataDir());
    study::RunOptions o;
    o.threads = *threads > 0 ? *threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    o.out = *out;
    o.resume = *resume;
    const study::EdgeResult result = study::runEdge(plan, o, dataDir(), interventionTrial());
    study::writeEdge(o.out, plan, result);
    study::plotEdge(o.out, dataDir());
    const study::Crossing& c = result.crossing;
    if (request->width)
      std::printf("%s: the 95%% interval %s width %g %s %zu trials\n", spec.name.c_str(), result.widthReached ? "reached" : "did not reach", *request->width,
                  result.widthReached ? "after" : "within", result.trials.size());
    std::printf("%s: %g%% success at %s = %s, 95%% [%s, %s] (%s), %zu trials\n  %s\n  %s\n", spec.name.c_str(), 100 * request->level,
                request->factor.c_str(), study::formatFactorValue(plan, c.estimate).c_str(),
                c.lowOpen ? "open" : study::formatFactorValue(plan, c.low).c_str(), c.highOpen ? "open" : study::formatFactorValue(plan, c.high).c_str(),
                study::whereOf(plan, result).c_str(), result.trials.size(), (o.out / "edge.json").c_str(), (o.out / "edge.md").c_str());
  });
}

}  // namespace panelsim::cli
