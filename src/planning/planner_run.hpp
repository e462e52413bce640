#pragma once
// One benchmark run of one planner on one problem, on the calling thread, recorded with the
// properties ompl::tools::Benchmark records (so Planner Arena reads them as its own). Internal to
// the planning layer.
#include <ompl/tools/benchmark/Benchmark.h>

#include <string>

#include "planning/planner_registry.hpp"
#include "planning/problem.hpp"

namespace panelsim::planning {

struct RunLimits {
  double maxTime = 1.0;            // s of solve()
  double maxMemory = 4096.0;       // MB the process may grow by
  double timeBetweenUpdates = 0.05;  // s between progress samples
  bool simplify = true;
};

struct PlannerRun {
  ompl::tools::Benchmark::RunProperties properties;
  ompl::tools::Benchmark::RunProgressData progress;  // empty for a planner without progress properties
  std::string crash;  // why the run has no result ("killed by signal 11 (Segmentation fault)"); empty when it finished
};

// Builds a fresh SimpleSetup and planner, solves with progress sampled race-free
// (progress_sampler.hpp), then records: time, memory, status ENUM, solved; when a path was found,
// approximate solution, solution difference, and the found path's length, smoothness, clearance,
// segments, correct solution (strict); with `simplify`, simplification time and the same of the
// simplified path; valid segment fraction, graph states and motions, and the planner data's own
// properties. Call inside an OmplSession seeded for the run. Exceptions pass through.
PlannerRun runPlanner(const PlanningProblem& problem, const PlannerSpec& spec, const RunLimits& limits);

// The record of a run that ended without a result: status CRASH, not solved, `seconds` until the
// end was seen, the signal that ended it ("crash signal INTEGER", left out when none did).
PlannerRun crashedRun(double seconds, const std::string& why, int signal);

}  // namespace panelsim::planning
