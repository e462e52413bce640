// panelsim bench-planners [WORLD] --planners FILE --runs N --time T [--out DIR]: an OMPL benchmark
// of a planner set on the approach problems, with its log, CSV, Markdown table and box plots; with
// --family FILE --problems N, on N problems sampled from a family (planners/families/).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/planning_common.hpp"
#include "planning/benchmark.hpp"
#include "planning/benchmark_tables.hpp"
#include "planning/family_tables.hpp"
#include "planning/problem_family.hpp"

namespace panelsim::cli {
namespace {

struct BenchArgs {
  std::string world, planners, hardWorld, family, out = "planner_benchmark";
  int runs = 10;
  int problems = 20;
  double time = 1.0;
  std::uint64_t seed = 1;
};

// Quotes a path for the shell.
std::string quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (const char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Box plots by scripts/plot_benchmark.py (matplotlib under the system Python); a warning, not a
// failure, when that is not there.
void plot(const std::filesystem::path& csv, const std::filesystem::path& out) {
  const std::filesystem::path script = dataDir() / "scripts" / "plot_benchmark.py";
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") != 0) {
    std::cerr << "bench-planners: warning: /usr/bin/python3 with matplotlib is missing; no box plots (apt-get install python3-matplotlib)\n";
    return;
  }
  const std::string command = "/usr/bin/python3 " + quoted(script) + " " + quoted(csv) + " " + quoted(out);
  if (std::system(command.c_str()) != 0) std::cerr << "bench-planners: warning: the box plots failed: " << command << "\n";
}

void reportCrashes(const std::vector<planning::RunRecord>& runs) {
  const auto crashed = std::count_if(runs.begin(), runs.end(), [](const planning::RunRecord& r) { return !r.crash.empty(); });
  if (crashed > 0) std::fprintf(stderr, "bench-planners: %td of %zu runs crashed (listed in summary.md)\n", crashed, runs.size());
}

planning::BenchmarkOptions benchmarkOptions(const BenchArgs& args) {
  planning::BenchmarkOptions options;
  options.runs = args.runs;
  options.timeLimit = args.time;
  options.seed = args.seed;
  return options;
}

// --family: the problems are sampled (their seed is the benchmark's), then benchmarked as usual.
void runFamily(const BenchArgs& args) {
  const auto family = planning::loadFamily(args.family, dataDir(),
                                          [](const std::filesystem::path& world) { return model::loadWorld(world, dataDir())->robot; });
  const auto planners = planning::loadPlannerSet(args.planners.empty() ? defaultPlannerSet() : std::filesystem::path(args.planners));
  const auto options = benchmarkOptions(args);
  std::fprintf(stderr, "bench-planners: sampling %d problems of the family %s\n", args.problems, family.name.c_str());
  const auto sample = planning::sampleFamily(family, args.problems, args.seed, [](const std::string& line) { std::cerr << line << "\n"; });
  std::vector<planning::BenchmarkProblem> problems;
  for (const auto& p : sample.problems) problems.push_back(p.bench);
  std::fprintf(stderr, "bench-planners: %zu planners × %zu problems (%d draws) × %d runs, at most %.3g s each\n", planners.size(),
               problems.size(), sample.draws, args.runs, args.time);
  const std::filesystem::path out = args.out;
  const auto runs = planning::runBenchmark(problems, planners, options, out, [](const std::string& line) { std::cerr << line << "\n"; });
  planning::writeRunsCsv(out / "runs.csv", runs);
  planning::writeProblemsCsv(out / "problems.csv", sample);
  planning::writeFamilySummary(out / "summary.md", family, sample, runs, options);
  reportCrashes(runs);
  std::printf("wrote %s: one OMPL log per problem (*.log, for ompl_benchmark_statistics), runs.csv, problems.csv, summary.md\n", out.c_str());
}

void run(const BenchArgs& args) {
  if (!args.family.empty()) return runFamily(args);
  const auto world = model::loadWorld(worldPath(args.world), dataDir())->robot;  // the scene as drawn
  const auto hard = model::loadWorld(args.hardWorld.empty() ? dataDir() / "worlds" / "tank_obstacle.yaml" : std::filesystem::path(args.hardWorld),
                                     dataDir())
                        ->robot;
  const auto planners = planning::loadPlannerSet(args.planners.empty() ? defaultPlannerSet() : std::filesystem::path(args.planners));
  const auto problems = planning::approachBenchmarkProblems(std::make_shared<const planning::CollisionModel>(world),
                                                            std::make_shared<const planning::CollisionModel>(hard));
  const auto options = benchmarkOptions(args);
  std::fprintf(stderr, "bench-planners: %zu planners × %zu problems × %d runs, at most %.3g s each\n", planners.size(), problems.size(),
               args.runs, args.time);
  const std::filesystem::path out = args.out;
  const auto runs = planning::runBenchmark(problems, planners, options, out, [](const std::string& line) { std::cerr << line << "\n"; });
  planning::writeRunsCsv(out / "runs.csv", runs);
  planning::writeSummaryMarkdown(out / "summary.md", runs, options);
  plot(out / "runs.csv", out);
  reportCrashes(runs);
  std::printf("wrote %s: one OMPL log per problem (*.log, for ompl_benchmark_statistics), runs.csv, summary.md, box plots (*.png)\n",
              out.c_str());
}

}  // namespace

void addBenchPlannersCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench-planners",
                                 "Compare planners on the approach problems of both tasks (initial posture → pre-manipulation,\n"
                                 "pre-manipulation → manipulation) and on the valve approach around the protective bar of\n"
                                 "worlds/tank_obstacle.yaml. Each planner's runs run in a process of their own: a planner that crashes\n"
                                 "is recorded as crashed and the others go on. Writes the OMPL logs, a CSV of every run, a Markdown\n"
                                 "table and box plots. With --family, on problems sampled from a family (clutter, panel poses) and\n"
                                 "reported against their difficulty. Progress goes to stderr.");
  auto args = std::make_shared<BenchArgs>();
  auto* world = cmd->add_option("world", args->world, "World file (YAML); default: worlds/tank.yaml");
  cmd->add_option("--planners", args->planners, "Planner set (YAML); default: planners/default.yaml");
  cmd->add_option("--runs", args->runs, "Runs per planner and problem (default 10)")->check(CLI::PositiveNumber);
  cmd->add_option("--time", args->time, "Time limit per run, s (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("--out", args->out, "Output folder (default planner_benchmark)");
  addSeedOption(cmd, args->seed, "Benchmark seed (default 1)");
  auto* hard = cmd->add_option("--hard-world", args->hardWorld, "World of the detour problem; default: worlds/tank_obstacle.yaml");
  auto* family = cmd->add_option("--family", args->family,
                                 "Family of problems (YAML, planners/families/): benchmark --problems problems sampled from it instead "
                                 "of the approach problems; its world is the family's")
                     ->excludes(world)
                     ->excludes(hard);
  cmd->add_option("--problems", args->problems, "Problems sampled from --family (default 20)")->check(CLI::PositiveNumber)->needs(family);
  cmd->callback([args] { run(*args); });
}

}  // namespace panelsim::cli
