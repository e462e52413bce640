#pragma once
// Planning a motion of the arm: the entry points of the planning layer, free of OMPL types.
//
//   plan(problem, planner, options)   any PlanningProblem with any planner of a planner set
//   planApproach(model, request)      the mission's call: from the joints the robot believes it
//                                     has to a task waypoint, in the scene as it believes it is
//   planPosture(scene, ...)           the mission's move between tasks: to a joint posture
//
// A call is a function of its inputs and seed: it runs inside an OmplSession (ompl_session.hpp),
// which seeds OMPL and keeps other threads' planning out until the path is simplified. With a
// planner that stops at its first solution (RRTConnect, RRT, KPIECE1, BKPIECE1, LBKPIECE1, EST,
// SBL, STRIDE, LazyPRM: tests/planning/planner_test.cpp), or any planner with
// PlanOptions::untilFirstSolution, the same seed gives the same path; the anytime planners
// otherwise use their whole time limit and so depend on the clock, and PRM's roadmap thread
// races its solution check (repeatable on the approach problems, not by design). Every solution is simplified (OMPL's PathSimplifier
// until it stops improving) and then verified continuously (motion.hpp): a path with a contact
// between the discrete checks is returned with status Unverified, never as solved.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planning/planner_registry.hpp"
#include "planning/problem.hpp"

namespace panelsim::planning {

enum class PlanStatus {
  Solved,
  InvalidStart,  // the start state is in contact
  NoGoal,        // the waypoint is unknown, out of reach, or every IK solution collides
  NotFound,      // no path within the time limit
  Unverified,    // a path was found but the continuous check found a contact on it
};
const char* planStatusName(PlanStatus status);  // "solved", "invalid start", ...

struct PlanOptions {
  double timeLimit = 1.0;  // s of planning, wall clock (a PlannerTerminationCondition, no thread)
  // Stop at the first exact solution, also for an anytime planner (RRTstar, PRMstar, ...), which
  // otherwise improves its path until timeLimit. With it a generous timeLimit is only a guard
  // against a planner that never finds one: what a test on a loaded or instrumented machine needs.
  bool untilFirstSolution = false;
  // A budget of collision checks (0: none) that ends the planning too: the same work on any
  // machine, so the same seed gives the same path however loaded the machine is, also for an
  // anytime planner, which then refines its path until the budget rather than until timeLimit.
  std::uint64_t checkBudget = 0;
  std::uint64_t seed = 1;
  bool simplify = true;
  bool verify = true;            // the continuous check of the final path
  bool measureClearance = true;  // clearance along the path (FCL distances at the resolution)
};

struct PlanResult {
  PlanStatus status = PlanStatus::NotFound;
  std::string message;                   // why, when not solved
  std::vector<model::JointVector> path;  // start … goal (simplified); empty unless a path was found
  double jaw = 0.0;                      // held along the path
  double length = 0.0;                   // joint-space length (rad, Euclidean)
  double clearance = 0.0;                // m: the smallest distance along the path, at the resolution
  std::string closestPair;               // where that distance is
  double planSeconds = 0.0, simplifySeconds = 0.0, verifySeconds = 0.0;
  std::uint64_t stateChecks = 0;         // collision checks of planning and simplification
  bool solved() const { return status == PlanStatus::Solved; }
};

PlanResult plan(const PlanningProblem& problem, const PlannerSpec& planner, const PlanOptions& options = {});

// How the mission plans (its `--approach planned`): with which planner, until what, from which seed.
struct MissionPlanner {
  std::uint64_t seed = 1;    // the trial's seed
  std::string planner = "RRTConnect";
  std::uint64_t checkBudget = 500000;  // collision checks: what ends the planning (PlanOptions)
  double timeLimit = 60.0;   // s, wall clock: a guard only (a plan it ends is not reproducible)
};

// What the mission asks for an approach.
struct ApproachRequest : MissionPlanner {
  model::Task task = model::Task::Valve;
  std::string waypoint = "pre_manipulation";
  model::JointVector start;  // the arm's joints, as the robot believes them
  double jaw = 0.0;          // the jaw opening to hold (rad)
  core::Pose bMo = core::Pose::Identity();  // the task object, as the robot estimates it (bMc · cMo)
};

// Places the environment from bMo (ScenePose::fromObjectEstimate), makes the approach problem and
// plans it. `model` is built once per world and shared (CollisionModel is immutable).
PlanResult planApproach(const std::shared_ptr<const CollisionModel>& model, const ApproachRequest& request);

// A joint-space move from `start` to the posture `goal` with the jaw held, in `scene` (the mission's
// move to the next task's initial posture, round what the straight move would touch). NoGoal when
// the posture itself collides, with the pair.
PlanResult planPosture(const std::shared_ptr<const Scene>& scene, const std::string& name, const model::JointVector& start,
                       const model::JointVector& goal, double jaw, const MissionPlanner& how);

}  // namespace panelsim::planning
