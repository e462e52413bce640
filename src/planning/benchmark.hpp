#pragma once
// Planner comparisons over the approach problems: one OMPL log per problem (read by
// `ompl_benchmark_statistics` into SQLite for Planner Arena) and one record per run, which
// benchmark_tables.hpp turns into runs.csv and summary.md.
//
// How the runs are made (contained_benchmark.hpp): on the planning thread with progress sampled
// race-free, each planner's runs in child processes so that a crash is a recorded run, each run
// seeded from (seed, problem, planner label, run index) with a fresh setup and planner. Runs are
// still timed: the optimising planners (RRT*, Informed RRT*, PRM*; BIT* until its path is
// optimal) do as many iterations as the clock allows, and PRM grows its roadmap while a thread of
// its own looks for a solution, so their numbers vary between benchmarks; planners that stop at
// their first solution (RRTConnect, KPIECE1, ...) give the same numbers for the same seed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planning/planner_registry.hpp"
#include "planning/problem.hpp"

namespace panelsim::planning {

struct BenchmarkProblem {
  std::string slug;  // file names: "valve_pre_manipulation"
  PlanningProblem problem;
};

// The problem of reaching `waypoint` of `task` in `model`'s world as its file states it, from
// where `panelsim plan` starts that leg (legStart), or why it cannot be posed.
ApproachProblem worldApproachProblem(const std::shared_ptr<const CollisionModel>& model, model::Task task, const std::string& waypoint);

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
  // s without a finished run before its process is killed and the run recorded as hung;
  // 0: 2 × timeLimit + 10 s (setup and simplification come on top of the solve).
  double hangAfter = 0.0;
};

// One run (NaN where the run found nothing).
struct RunRecord {
  std::string problem, planner;
  int run = 0;
  bool solved = false;
  std::string status;              // "solved", "approximate", "timeout", "crashed", ... (runStatusWord)
  std::string crash;               // why a crashed run has no result: "killed by signal 11 (Segmentation fault)"
  double time = 0.0;               // s; for a crashed run, until the crash was seen
  double length = 0.0;             // rad, as found
  double clearance = 0.0;          // m, at the path's vertices (OMPL's PathGeometric::clearance)
  double simplifiedLength = 0.0;   // rad, after OMPL's simplifier
  double simplifiedClearance = 0.0;
  double simplifyTime = 0.0;       // s
};

// Runs every planner on every problem, writes `<outDir>/<slug>.log` for each problem and returns
// the runs. `progress` receives a line as each run starts and when a run crashed (the CLI prints
// them on stderr). Call it holding no OmplSession.
std::vector<RunRecord> runBenchmark(const std::vector<BenchmarkProblem>& problems, const std::vector<PlannerSpec>& planners,
                                    const BenchmarkOptions& options, const std::filesystem::path& outDir,
                                    const std::function<void(const std::string&)>& progress);

}  // namespace panelsim::planning
