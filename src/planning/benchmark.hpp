#pragma once
// Planner comparisons: ompl::tools::Benchmark over the approach problems, and the tables drawn
// from it. One OMPL log per problem (read by `ompl_benchmark_statistics` into SQLite for Planner
// Arena), one CSV row per run, and a Markdown summary.
//
// Seeds: each problem's benchmark runs in one OmplSession seeded from the benchmark seed and the
// problem, so the sequence of runs starts from the same generator state; runs are still timed, so
// anytime planners and PRM's thread make the numbers vary from one benchmark to the next.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "planning/planner_registry.hpp"
#include "planning/problem.hpp"

namespace panelsim::planning {

struct BenchmarkProblem {
  std::string slug;  // file names: "valve_pre_manipulation"
  PlanningProblem problem;
};

// The approach problems of both tasks in `world` (initial posture → pre-manipulation,
// pre-manipulation → manipulation) and the valve's initial → pre-manipulation in `hardWorld`
// (tank_obstacle.yaml: a bar across the way). Throws core::InputError naming a problem that
// cannot be posed (a waypoint out of reach, or its every IK solution in collision).
std::vector<BenchmarkProblem> approachBenchmarkProblems(const std::shared_ptr<const CollisionModel>& world,
                                                        const std::shared_ptr<const CollisionModel>& hardWorld);

struct BenchmarkOptions {
  int runs = 10;
  double timeLimit = 1.0;  // s per run
  std::uint64_t seed = 1;
};

// One run, as the OMPL log has it (NaN where the run found nothing).
struct RunRecord {
  std::string problem, planner;
  int run = 0;
  bool solved = false;
  double time = 0.0;               // s
  double length = 0.0;             // rad, as found
  double clearance = 0.0;          // m, at the path's vertices (OMPL's PathGeometric::clearance)
  double simplifiedLength = 0.0;   // rad, after OMPL's simplifier
  double simplifiedClearance = 0.0;
  double simplifyTime = 0.0;       // s
};

// Runs every planner on every problem, writes `<outDir>/<slug>.log` for each problem and returns
// the runs. `progress` receives one line per run (the CLI prints them on stderr).
std::vector<RunRecord> runBenchmark(const std::vector<BenchmarkProblem>& problems, const std::vector<PlannerSpec>& planners,
                                    const BenchmarkOptions& options, const std::filesystem::path& outDir,
                                    const std::function<void(const std::string&)>& progress);

void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRecord>& runs);
// Per problem and planner: success %, time median and p90, medians of length, clearance and
// simplified length over the solved runs.
void writeSummaryMarkdown(const std::filesystem::path& file, const std::vector<RunRecord>& runs, const BenchmarkOptions& options);

}  // namespace panelsim::planning
