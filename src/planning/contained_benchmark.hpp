#pragma once
// ompl::tools::Benchmark with its run loop replaced (benchmark() is virtual, exp_ protected): OMPL's
// own writer (saveResultsToFile) still writes the log that ompl_benchmark_statistics and Planner
// Arena read, while the runs are made as panelsim needs them (issue 17). Internal to planning.
//  - Every run on the planning thread, progress properties sampled without a race
//    (progress_sampler.hpp), not by OMPL's collector thread, which crashed BIT*.
//  - Each planner's runs in child processes (isolated_runs.hpp): a crash or a hang is a run with
//    status CRASH, and the other planners' runs complete.
//  - Each run seeded from (benchmark seed, problem slug, planner label, run index) with a fresh
//    SimpleSetup and planner, so its numbers do not depend on the planners or runs before it.
//    Planners that stop on time (RRT*, Informed RRT*, PRM*, BIT*) still run as many iterations
//    as the clock allows, and PRM races its own solution thread, so their numbers still vary.
// The log's "random seed" is the benchmark seed, from which every run's seed is derived. Of the
// Request, maxTime, maxMem, runCount (at least 1), timeBetweenUpdates and simplify are used;
// progress goes to the event callback, not stdout, and OMPL's console output is off in the runs.
#include <ompl/tools/benchmark/Benchmark.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planning/planner_registry.hpp"
#include "planning/planner_run.hpp"
#include "planning/problem.hpp"

namespace panelsim::planning {

class ContainedBenchmark : public ompl::tools::Benchmark {
 public:
  struct Settings {
    std::string slug;          // names the problem in the run seeds
    std::uint64_t seed = 1;    // the benchmark seed
    double hangAfter = 10.0;   // s without a finished run before a child is killed
    // A run of the planner labelled `planner` starts (finished null) or has ended.
    std::function<void(const std::string& planner, int run, const PlannerRun* finished)> event;
  };

  // `setup` is the problem's (makeSetup), for the log's setup section; the caller must not hold
  // an OmplSession while benchmark() runs.
  ContainedBenchmark(ompl::geometric::SimpleSetup& setup, PlanningProblem problem, std::vector<PlannerSpec> planners, Settings settings);

  void benchmark(const Request& request) override;

  // Per planner and run, why the run has no result; empty when it has one.
  const std::vector<std::vector<std::string>>& crashes() const { return crashes_; }

 private:
  void describePlanners();

  PlanningProblem problem_;
  std::vector<PlannerSpec> specs_;
  Settings settings_;
  std::vector<std::vector<std::string>> crashes_;
};

// The seed of one run: a function of these four alone.
std::uint64_t runSeed(std::uint64_t benchmarkSeed, const std::string& slug, const std::string& label, int run);

}  // namespace panelsim::planning
