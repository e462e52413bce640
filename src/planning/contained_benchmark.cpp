#include "planning/contained_benchmark.hpp"

#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cassert>
#include <sstream>

#include "core/random.hpp"
#include "planning/isolated_runs.hpp"
#include "planning/ompl_planners.hpp"
#include "planning/ompl_session.hpp"

namespace panelsim::planning {

std::uint64_t runSeed(std::uint64_t benchmarkSeed, const std::string& slug, const std::string& label, int run) {
  return core::streamSeed(benchmarkSeed, "benchmark run\n" + slug + "\n" + label + "\n" + std::to_string(run));
}

ContainedBenchmark::ContainedBenchmark(ompl::geometric::SimpleSetup& setup, PlanningProblem problem, std::vector<PlannerSpec> planners,
                                       Settings settings)
    : ompl::tools::Benchmark(setup, problem.name), problem_(std::move(problem)), specs_(std::move(planners)), settings_(std::move(settings)) {}

// The log's header and per-planner sections, from one instance of each planner set up on the
// problem as Benchmark sets them up: names, parameters (after setup, which fills in defaults such
// as the range), progress property names, and the setup text.
void ContainedBenchmark::describePlanners() {
  const OmplSession session(core::streamSeed(settings_.seed, settings_.slug));
  const ompl::base::SpaceInformationPtr& si = gsetup_->getSpaceInformation();
  if (!si->isSetup()) si->setup();
  planners_.clear();
  exp_.planners.assign(specs_.size(), {});
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    addPlanner(makePlanner(specs_[i], si));
    const ompl::base::PlannerPtr& planner = planners_.back();
    planner->setProblemDefinition(gsetup_->getProblemDefinition());
    planner->setup();
    PlannerExperiment& experiment = exp_.planners[i];
    experiment.name = "geometric_" + planner->getName();
    planner->params().getParams(experiment.common);
    si->params().getParams(experiment.common);
    if (!planner->getPlannerProgressProperties().empty()) {
      // The writer prints each sample's values in std::map order: the names must be sorted too.
      experiment.progressPropertyNames.push_back("time REAL");
      for (const auto& [name, read] : planner->getPlannerProgressProperties()) experiment.progressPropertyNames.push_back(name);
      std::sort(experiment.progressPropertyNames.begin(), experiment.progressPropertyNames.end());
    }
  }
  std::stringstream info;
  gsetup_->print(info);
  info << "\nProperties of benchmarked planners:\n";
  for (const auto& planner : planners_) planner->printProperties(info);
  exp_.setupInfo = info.str();
}

void ContainedBenchmark::benchmark(const Request& request) {
  assert(request.runCount >= 1 && "a run count of 0 (as many runs as fit in maxTime) is not supported");
  exp_.maxTime = request.maxTime;
  exp_.maxMem = request.maxMem;
  exp_.runCount = request.runCount;
  exp_.host = ompl::machine::getHostname();
  exp_.cpuInfo = ompl::machine::getCPUInfo();
  exp_.seed = static_cast<std::uint_fast32_t>(settings_.seed);  // 64 bits wide on Linux x86-64 and aarch64
  exp_.startTime = ompl::time::now();
  describePlanners();
  crashes_.assign(specs_.size(), {});

  const RunLimits limits{request.maxTime, request.maxMem, request.timeBetweenUpdates, request.simplify};
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const PlannerSpec& spec = specs_[i];
    const auto runOne = [&](int run) {
      ompl::msg::noOutputHandler();
      const OmplSession session(runSeed(settings_.seed, settings_.slug, spec.label, run));
      return runPlanner(problem_, spec, limits);
    };
    const auto event = [&](int run, const PlannerRun* finished) {
      if (settings_.event) settings_.event(spec.label, run, finished);
    };
    PlannerExperiment& experiment = exp_.planners[i];
    for (PlannerRun& run : runIsolated(static_cast<int>(request.runCount), runOne, settings_.hangAfter, event)) {
      experiment.runs.push_back(std::move(run.properties));
      // One progress line per run, an empty one for a run that crashed, or the log reader pairs
      // progress with the wrong runs.
      if (!experiment.progressPropertyNames.empty()) experiment.runsProgressData.push_back(std::move(run.progress));
      crashes_[i].push_back(std::move(run.crash));
    }
  }
  exp_.totalDuration = ompl::time::seconds(ompl::time::now() - exp_.startTime);
}

}  // namespace panelsim::planning
