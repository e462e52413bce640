#include "planning/planner_run.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/String.h>

#include <chrono>

#include "planning/ompl_planners.hpp"
#include "planning/ompl_setup.hpp"
#include "planning/progress_sampler.hpp"

namespace panelsim::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kBytesPerMB = 1024.0 * 1024.0;

std::string flag(bool b) { return b ? "1" : "0"; }

// The path's measures under OMPL's names, `prefix` "" for the path found, "simplified " after the
// simplifier. The strict check quadruples the state space's segment count factor, as Benchmark's
// does; ArmMotionValidator checks at its own resolution, so for this arm both checks agree.
void recordPath(ompl::tools::Benchmark::RunProperties& run, const std::string& prefix, og::SimpleSetup& setup) {
  og::PathGeometric& path = setup.getSolutionPath();
  run[prefix + "solution length REAL"] = ompl::toString(path.length());
  run[prefix + "solution smoothness REAL"] = ompl::toString(path.smoothness());
  run[prefix + "solution clearance REAL"] = ompl::toString(path.clearance());
  run[prefix + "solution segments INTEGER"] = std::to_string(path.getStateCount() - 1);
  run[prefix + "correct solution BOOLEAN"] = flag(path.check());
  const unsigned int factor = setup.getStateSpace()->getValidSegmentCountFactor();
  setup.getStateSpace()->setValidSegmentCountFactor(factor * 4);
  run[prefix + "correct solution strict BOOLEAN"] = flag(path.check());
  setup.getStateSpace()->setValidSegmentCountFactor(factor);
}

}  // namespace

PlannerRun runPlanner(const PlanningProblem& problem, const PlannerSpec& spec, const RunLimits& limits) {
  const auto setup = makeSetup(problem);
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  const ob::PlannerPtr planner = makePlanner(spec, si);
  setup->setPlanner(planner);
  setup->setup();

  const ompl::machine::MemUsage_t memoryBefore = ompl::machine::getProcessMemoryUsage();
  const SampledSolve solve = solveSampled(*planner, limits.maxTime,
                                          memoryBefore + static_cast<ompl::machine::MemUsage_t>(limits.maxMemory * kBytesPerMB),
                                          limits.timeBetweenUpdates);
  const ompl::machine::MemUsage_t memoryAfter = ompl::machine::getProcessMemoryUsage();

  PlannerRun out;
  out.progress = solve.progress;
  auto& run = out.properties;
  run["time REAL"] = ompl::toString(solve.seconds);
  run["memory REAL"] = ompl::toString(memoryAfter > memoryBefore ? static_cast<double>(memoryAfter - memoryBefore) / kBytesPerMB : 0.0);
  run["status ENUM"] = std::to_string(static_cast<int>(static_cast<ob::PlannerStatus::StatusType>(solve.status)));
  run["solved BOOLEAN"] = flag(setup->haveExactSolutionPath());
  run["valid segment fraction REAL"] = ompl::toString(si->getMotionValidator()->getValidMotionFraction());
  if (setup->haveSolutionPath()) {
    run["approximate solution BOOLEAN"] = flag(setup->getProblemDefinition()->hasApproximateSolution());
    run["solution difference REAL"] = ompl::toString(setup->getProblemDefinition()->getSolutionDifference());
    recordPath(run, "", *setup);
    if (limits.simplify) {
      const auto start = std::chrono::steady_clock::now();
      setup->simplifySolution();
      run["simplification time REAL"] = ompl::toString(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      recordPath(run, "simplified ", *setup);
    }
  }
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  run["graph states INTEGER"] = std::to_string(data.numVertices());
  run["graph motions INTEGER"] = std::to_string(data.numEdges());
  for (const auto& [name, value] : data.properties) run[name] = value;
  return out;
}

PlannerRun crashedRun(double seconds, const std::string& why, int signal) {
  PlannerRun out;
  out.crash = why;
  out.properties["time REAL"] = ompl::toString(seconds);
  out.properties["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
  out.properties["solved BOOLEAN"] = "0";
  if (signal > 0) out.properties["crash signal INTEGER"] = std::to_string(signal);
  return out;
}

}  // namespace panelsim::planning
