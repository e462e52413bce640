#include "planning/planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathSimplifier.h>

#include <atomic>
#include <chrono>
#include <limits>

#include "planning/ompl_planners.hpp"
#include "planning/ompl_session.hpp"
#include "planning/ompl_setup.hpp"

namespace panelsim::planning {
namespace {

namespace ob = ompl::base;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Simplification with OMPL's PathSimplifier, by its shortening steps only: drop vertices,
// collapse close ones, shortcut, drop again. Its default simplify() also smooths with B-splines
// and searches the goal region again, which adds vertices an arm controller does not want and
// re-checks long motions several times (2 ms of a 3 ms RRTConnect plan on the valve approach).
void simplify(const ob::SpaceInformationPtr& si, ompl::geometric::PathGeometric& path) {
  if (path.getStateCount() < 3) return;
  ompl::geometric::PathSimplifier simplifier(si);
  simplifier.reduceVertices(path);
  simplifier.collapseCloseVertices(path);
  simplifier.shortcutPath(path);
  simplifier.reduceVertices(path);
}

void measure(const PlanningProblem& problem, PlanResult& r) {
  const Scene& scene = *problem.scene;
  r.clearance = std::numeric_limits<double>::infinity();
  const auto visit = [&](const model::JointVector& q) {
    const Clearance c = scene.clearance(q, problem.jaw);
    if (c.distance < r.clearance) {
      r.clearance = c.distance;
      r.closestPair = c.pairName;
    }
  };
  visit(r.path.front());
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const ArmState a{r.path[i], problem.jaw}, b{r.path[i + 1], problem.jaw};
    const int n = stepsFor(scene.model(), a, b, problem.resolution);
    for (int k = 1; k <= n; ++k) visit(interpolate(a, b, static_cast<double>(k) / n).q);
  }
}

PlanOptions missionOptions(const MissionPlanner& how) {
  PlanOptions options;
  options.timeLimit = how.timeLimit;
  options.checkBudget = how.checkBudget;
  options.seed = how.seed;
  return options;
}

}  // namespace

const char* planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::NoGoal: return "no goal";
    case PlanStatus::NotFound: return "not found";
    case PlanStatus::Unverified: return "unverified";
  }
  return "?";
}

PlanResult plan(const PlanningProblem& problem, const PlannerSpec& planner, const PlanOptions& options) {
  PlanResult r;
  r.jaw = problem.jaw;
  const Scene& scene = *problem.scene;
  if (auto c = scene.deepestContact(problem.start, problem.jaw)) {
    r.status = PlanStatus::InvalidStart;
    r.message = "the start is in contact: " + c->pairName;
    return r;
  }
  if (problem.goals.empty()) {
    r.status = PlanStatus::NoGoal;
    r.message = "the goal region is empty";
    return r;
  }
  const std::uint64_t checksBefore = scene.checks();
  {
    const OmplSession session(options.seed);
    auto setup = makeSetup(problem);
    setup->setPlanner(makePlanner(planner, setup->getSpaceInformation()));
    // The first solution ends the run three ways, since planners differ in what they look at: an
    // objective that any path satisfies (the anytime planners' own stop: RRTstar, BITstar, ...),
    // an intermediate solution reported, or a solution in the problem definition.
    auto firstFound = std::make_shared<std::atomic<bool>>(false);  // PRM reports from its own threads
    if (options.untilFirstSolution) {
      auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(setup->getSpaceInformation());
      objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
      setup->setOptimizationObjective(objective);
      setup->getProblemDefinition()->setIntermediateSolutionCallback(
          [firstFound](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) { *firstFound = true; });
    }
    setup->setup();
    auto start = std::chrono::steady_clock::now();
    const auto overBudget = [&scene, checksBefore, budget = options.checkBudget] { return budget > 0 && scene.checks() - checksBefore >= budget; };
    try {
      ob::PlannerTerminationCondition stop = ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(options.timeLimit),
                                                                               ob::PlannerTerminationCondition(overBudget));
      if (options.untilFirstSolution) {
        stop = ob::plannerOrTerminationCondition(
            stop, ob::plannerOrTerminationCondition(ob::exactSolnPlannerTerminationCondition(setup->getProblemDefinition()),
                                                    ob::PlannerTerminationCondition([firstFound] { return firstFound->load(); })));
      }
      setup->solve(stop);
    } catch (const std::exception& e) {
      // OMPL reports a planner that cannot work on the problem by throwing: a result, not a crash.
      r.status = PlanStatus::NotFound;
      r.message = planner.label + " failed: " + e.what();
      return r;
    }
    r.planSeconds = secondsSince(start);
    if (!setup->haveExactSolutionPath()) {
      r.status = PlanStatus::NotFound;
      r.message = overBudget() ? "no path found by " + planner.label + " within " + std::to_string(options.checkBudget) + " collision checks"
                               : "no path found by " + planner.label + " within " + core::formatNumber(options.timeLimit) + " s (wall clock)";
      return r;
    }
    ompl::geometric::PathGeometric& path = setup->getSolutionPath();
    if (options.simplify) {
      start = std::chrono::steady_clock::now();
      simplify(setup->getSpaceInformation(), path);
      r.simplifySeconds = secondsSince(start);
    }
    const auto& states = path.getStates();
    for (const ob::State* s : states) r.path.push_back(toJoints(s, scene.model().arm().dof()));
  }
  r.stateChecks = scene.checks() - checksBefore;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) r.length += (r.path[i + 1] - r.path[i]).norm();
  r.status = PlanStatus::Solved;
  if (options.verify) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<ArmState> states;
    for (const auto& q : r.path) states.push_back({q, problem.jaw});
    const auto contact = verifyPath(scene, states, problem.resolution);
    r.verifySeconds = secondsSince(start);
    if (contact) {
      r.status = PlanStatus::Unverified;
      r.message = "the continuous check found " + contact->contact.pairName + " in contact on segment " + std::to_string(contact->segment) +
                  " at " + core::formatNumber(contact->fraction);
    }
  }
  if (options.measureClearance) measure(problem, r);
  return r;
}

PlanResult planApproach(const std::shared_ptr<const CollisionModel>& model, const ApproachRequest& request) {
  const Scene scene(model, ScenePose::fromObjectEstimate(model->robot(), request.task, request.bMo));
  const ApproachProblem approach = approachProblem(scene, request.task, request.waypoint, request.start, request.jaw, request.bMo);
  if (!approach.problem) {
    PlanResult r;
    r.status = PlanStatus::NoGoal;
    r.message = approach.error->message;
    r.jaw = request.jaw;
    return r;
  }
  return plan(*approach.problem, plannerOfType(request.planner), missionOptions(request));
}

PlanResult planPosture(const std::shared_ptr<const Scene>& scene, const std::string& name, const model::JointVector& start,
                       const model::JointVector& goal, double jaw, const MissionPlanner& how) {
  if (!scene->isFree(goal, jaw)) {
    PlanResult r;
    r.status = PlanStatus::NoGoal;
    const auto contact = scene->deepestContact(goal, jaw);
    r.message = "the posture collides" + (contact ? " (" + contact->pairName + ")" : std::string());
    r.jaw = jaw;
    return r;
  }
  PlanningProblem problem;
  problem.name = name;
  problem.scene = scene;
  problem.start = start;
  problem.jaw = jaw;
  problem.goals = {goal};
  return plan(problem, plannerOfType(how.planner), missionOptions(how));
}

}  // namespace panelsim::planning
