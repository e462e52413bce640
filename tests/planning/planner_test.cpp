#include "planning/planner.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "model/kinematics.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

const std::shared_ptr<const planning::CollisionModel>& obstacleModel() {
  static const auto m = std::make_shared<const planning::CollisionModel>(test::loadShippedWorld("tank_obstacle.yaml"));
  return m;
}

// The tests stop a planner at its first solution, so the time limit is only a guard against one
// that never finds it: a test must not race the wall clock (an instrumented build on a loaded
// machine plans many times slower), and the same seed then gives the same path however slow.
planning::PlanOptions firstSolution() {
  planning::PlanOptions o;
  o.timeLimit = 120.0;
  o.untilFirstSolution = true;
  o.measureClearance = false;
  return o;
}

planning::PlanResult planWith(const planning::PlanningProblem& p, const std::string& type, std::uint64_t seed) {
  planning::PlanOptions o = firstSolution();
  o.seed = seed;
  return planning::plan(p, planning::plannerOfType(type), o);
}

// The valve's approach from its initial posture, on the world's own object pose.
planning::ApproachRequest valveRequest(const planning::CollisionModel& model) {
  const auto& w = model.robot();
  planning::ApproachRequest request;
  request.task = model::Task::Valve;
  request.start = w.initialArmPosture(model::Task::Valve);
  request.bMo = w.bMo(model::Task::Valve);
  return request;
}

bool samePath(const planning::PlanResult& a, const planning::PlanResult& b) {
  if (a.path.size() != b.path.size()) return false;
  for (std::size_t i = 0; i < a.path.size(); ++i)
    if ((a.path[i] - b.path[i]).norm() > 0.0) return false;
  return true;
}

}  // namespace

TEST(Planner, EveryRegisteredPlannerSolvesTheEasyApproach) {
  // With the parameters of the default set where it has the planner, else OMPL's defaults.
  const auto problem = test::valveApproach(test::tankModel());
  const auto set = planning::loadPlannerSet(test::sourceDir() / "planners" / "default.yaml");
  for (const std::string& type : planning::plannerTypes()) {
    planning::PlannerSpec spec = planning::plannerOfType(type);
    for (const auto& s : set)
      if (s.type == type) spec = s;
    const auto r = planning::plan(problem, spec, firstSolution());
    EXPECT_TRUE(r.solved()) << type << ": " << r.message;
    ASSERT_FALSE(r.path.empty()) << type;
    EXPECT_EQ((r.path.front() - problem.start).norm(), 0.0) << type;
    EXPECT_LT((r.path.back() - problem.goals.front()).norm(), 1e-9) << type;
  }
}

TEST(Planner, AnAnytimePlannerImprovesUntilItsTimeLimitUnlessTheFirstSolutionStopsIt) {
  // RRTstar's objective (path length, no cost threshold) is never satisfied, so only the
  // termination condition ends it: the time limit, or the first solution when asked (else this
  // test would wait out firstSolution()'s 120 s guard). A bound from below only: a loaded machine
  // makes planning slower, never faster.
  const auto problem = test::valveApproach(test::tankModel());
  planning::PlanOptions anytime;
  anytime.timeLimit = 1.0;
  anytime.measureClearance = false;
  const auto improved = planning::plan(problem, planning::plannerOfType("RRTstar"), anytime);
  ASSERT_TRUE(improved.solved()) << improved.message;
  EXPECT_GE(improved.planSeconds, anytime.timeLimit);
  const auto first = planning::plan(problem, planning::plannerOfType("RRTstar"), firstSolution());
  ASSERT_TRUE(first.solved()) << first.message;
}

TEST(Planner, TheBarForcesADetourThatIsVerified) {
  const auto problem = test::valveApproach(obstacleModel());
  const planning::ArmState a{problem.start, 0.0}, b{problem.goals.front(), 0.0};
  ASSERT_TRUE(planning::firstContactDiscrete(*problem.scene, a, b).has_value()) << "the straight way must be blocked";
  const auto r = planWith(problem, "RRTConnect", 1);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_GE(r.path.size(), 3u);
  EXPECT_GT(r.length, (b.q - a.q).norm());
  std::vector<planning::ArmState> states;
  for (const auto& q : r.path) states.push_back({q, 0.0});
  EXPECT_FALSE(planning::verifyPath(*problem.scene, states).has_value());
}

TEST(Planner, TheSameSeedGivesTheSamePath) {
  const auto problem = test::valveApproach(obstacleModel());
  for (const char* type : {"RRTConnect", "RRT", "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL", "STRIDE", "LazyPRM"}) {
    const auto first = planWith(problem, type, 42);
    ASSERT_TRUE(first.solved()) << type;
    EXPECT_TRUE(samePath(first, planWith(problem, type, 42))) << type;
  }
  int distinct = 0;
  const auto reference = planWith(problem, "RRTConnect", 1);
  for (std::uint64_t seed = 2; seed <= 6; ++seed) distinct += samePath(reference, planWith(problem, "RRTConnect", seed)) ? 0 : 1;
  EXPECT_GE(distinct, 3) << "different seeds should explore differently";
}

TEST(Planner, ConcurrentPlanningDoesNotLeakSeeds) {
  // Two threads planning at once, each with its own seed, get what they get alone.
  const auto problem = test::valveApproach(obstacleModel());
  const auto aloneA = planWith(problem, "RRTConnect", 7);
  const auto aloneB = planWith(problem, "KPIECE1", 8);
  bool allSame = true;
  std::thread ta([&] {
    for (int k = 0; k < 10; ++k) allSame = allSame && samePath(aloneA, planWith(problem, "RRTConnect", 7));
  });
  bool allSameB = true;
  std::thread tb([&] {
    for (int k = 0; k < 10; ++k) allSameB = allSameB && samePath(aloneB, planWith(problem, "KPIECE1", 8));
  });
  ta.join();
  tb.join();
  EXPECT_TRUE(allSame);
  EXPECT_TRUE(allSameB);
}

TEST(Planner, ApproachesPlanOnTheBelievedObjectPose) {
  const auto& w = test::tankModel()->robot();
  planning::ApproachRequest request = valveRequest(*test::tankModel());
  request.bMo.translation() += core::Vec3(0.0, 0.02, -0.01);  // the estimate is 2.2 cm off the truth
  const auto r = planning::planApproach(test::tankModel(), request);
  ASSERT_TRUE(r.solved()) << r.message;
  const core::Vec3 believed = request.bMo * core::Vec3(0.0, 0.0, -0.07);
  EXPECT_LT((model::tipPose(w.arm, r.path.back()).translation() - believed).norm(), 1e-9);
  EXPECT_GT(r.clearance, 0.0);
  EXPECT_FALSE(r.closestPair.empty());

  planning::ApproachRequest unknown = request;
  unknown.waypoint = "grasp";
  const auto u = planning::planApproach(test::tankModel(), unknown);
  EXPECT_EQ(u.status, planning::PlanStatus::NoGoal);
  EXPECT_NE(u.message.find("has no waypoint 'grasp' (it has: pre_manipulation, manipulation)"), std::string::npos) << u.message;

  planning::ApproachRequest folded = request;
  folded.start[2] = 3.0;  // past the elbow limit, folded into itself
  EXPECT_EQ(planning::planApproach(test::tankModel(), folded).status, planning::PlanStatus::InvalidStart);
}

TEST(Planner, AnApproachEndsAtItsCheckBudgetSoEveryMachinePlansTheSamePath) {
  // A trial's approach is ended by a number of collision checks, not by the wall clock: an anytime
  // planner (which would refine its path for as long as it is let) plans the same path twice
  // whatever the machine's load, having used its whole budget. The guard is generous (120 s).
  planning::ApproachRequest request = valveRequest(*test::tankModel());
  request.planner = "RRTstar";
  request.checkBudget = 20000;
  request.timeLimit = 120.0;
  const auto a = planning::planApproach(test::tankModel(), request);
  ASSERT_TRUE(a.solved()) << a.message;
  EXPECT_GE(a.stateChecks, request.checkBudget);
  const auto b = planning::planApproach(test::tankModel(), request);
  EXPECT_TRUE(samePath(a, b));
  EXPECT_EQ(a.stateChecks, b.stateChecks);

  // Around the bar, a budget too small to find the detour says what ended the search.
  planning::ApproachRequest blocked = valveRequest(*obstacleModel());
  blocked.checkBudget = 5;
  blocked.timeLimit = 120.0;
  const auto none = planning::planApproach(obstacleModel(), blocked);
  EXPECT_EQ(none.status, planning::PlanStatus::NotFound);
  EXPECT_NE(none.message.find("no path found by RRTConnect within 5 collision checks"), std::string::npos) << none.message;
}

TEST(Planner, LaterWaypointsStartWhereThePreviousLegEnded) {
  const planning::Scene scene = test::tankScene();
  const auto& w = scene.model().robot();
  const auto first = planning::legStart(scene, model::Task::HotStab, "pre_manipulation", w.bMo(model::Task::HotStab));
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ((*first - w.initialArmPosture(model::Task::HotStab)).norm(), 0.0);
  const auto second = planning::legStart(scene, model::Task::HotStab, "manipulation", w.bMo(model::Task::HotStab));
  ASSERT_TRUE(second.has_value());
  const core::Vec3 pre = w.waypointInBase(model::Task::HotStab, -0.07);
  EXPECT_LT((model::tipPose(w.arm, *second).translation() - pre).norm(), 1e-9);
}

TEST(Planner, TheMoveBetweenTasksGoesRoundTheBarTheStraightMoveMeets) {
  // The mission's move from the valve's pre-manipulation waypoint to the hot-stab's initial
  // posture on worlds/tank_obstacle.yaml: the straight joint move sweeps the arm through the
  // protective bar (as results/approach/obstacle's unplanned moves did); planPosture's path does
  // not touch it, checked continuously segment by segment.
  const auto& w = obstacleModel()->robot();
  const auto scene = std::make_shared<const planning::Scene>(obstacleModel(), planning::ScenePose::fromWorld(w));
  const auto pre = planning::legStart(*scene, model::Task::Valve, "manipulation", w.bMo(model::Task::Valve));
  ASSERT_TRUE(pre.has_value());
  const model::JointVector goal = w.initialArmPosture(model::Task::HotStab);
  const double jaw = w.initialJaw(model::Task::Valve);
  const auto straight = planning::firstContactContinuous(*scene, {*pre, jaw}, {goal, jaw});
  ASSERT_TRUE(straight.has_value());
  EXPECT_NE(straight->contact.pairName.find("protective_bar"), std::string::npos) << straight->contact.pairName;

  planning::MissionPlanner how;
  how.timeLimit = 120.0;  // a guard: the check budget ends the search
  const auto plan = planning::planPosture(scene, "hotstab: → initial posture", *pre, goal, jaw, how);
  ASSERT_TRUE(plan.solved()) << plan.message;
  EXPECT_EQ((plan.path.front() - *pre).norm(), 0.0);
  EXPECT_EQ((plan.path.back() - goal).norm(), 0.0);
  std::vector<planning::ArmState> states;
  for (const auto& q : plan.path) states.push_back({q, jaw});
  EXPECT_FALSE(planning::verifyPath(*scene, states).has_value());
  // The same seed, the same path.
  EXPECT_TRUE(samePath(plan, planning::planPosture(scene, "again", *pre, goal, jaw, how)));

  // A posture inside the bar is no goal, and says which pair.
  model::JointVector folded = goal;
  folded[2] = 3.0;
  const auto none = planning::planPosture(scene, "folded", *pre, folded, jaw, how);
  EXPECT_EQ(none.status, planning::PlanStatus::NoGoal);
  EXPECT_NE(none.message.find("the posture collides ("), std::string::npos) << none.message;
}
