#include "planning/ompl_setup.hpp"

#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <queue>

#include "model/kinematics.hpp"

namespace panelsim::planning {

namespace ob = ompl::base;

ob::StateSpacePtr makeArmSpace(const model::ArmModel& arm) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(arm.dof());
  ob::RealVectorBounds bounds(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    const model::Joint& j = arm.armJoint(i);
    bounds.setLow(i, std::isfinite(j.lower) ? j.lower : -M_PI);
    bounds.setHigh(i, std::isfinite(j.upper) ? j.upper : M_PI);
    space->setDimensionName(i, j.name);
  }
  space->setBounds(bounds);
  space->registerDefaultProjection(std::make_shared<TipProjection>(space.get(), arm));
  return space;
}

model::JointVector toJoints(const ob::State* state, int dof) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  model::JointVector q(dof);
  for (int i = 0; i < dof; ++i) q[i] = s->values[i];
  return q;
}

void fromJoints(const model::JointVector& q, ob::State* state) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < q.size(); ++i) s->values[i] = q[i];
}

ArmValidityChecker::ArmValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, double jaw)
    : ob::StateValidityChecker(si), scene_(std::move(scene)), jaw_(jaw), dof_(scene_->model().arm().dof()) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool ArmValidityChecker::isValid(const ob::State* state) const { return scene_->isFree(toJoints(state, dof_), jaw_); }

bool ArmValidityChecker::isValid(const ob::State* state, double& dist) const {
  dist = clearance(state);
  return dist > 0.0 && isValid(state);
}

double ArmValidityChecker::clearance(const ob::State* state) const { return scene_->clearance(toJoints(state, dof_), jaw_).distance; }

ArmMotionValidator::ArmMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, double jaw, double resolution)
    : ob::MotionValidator(si), scene_(std::move(scene)), jaw_(jaw), resolution_(resolution), dof_(scene_->model().arm().dof()) {}

int ArmMotionValidator::steps(const ob::State* s1, const ob::State* s2) const {
  return stepsFor(scene_->model(), {toJoints(s1, dof_), jaw_}, {toJoints(s2, dof_), jaw_}, resolution_);
}

bool ArmMotionValidator::free(const model::JointVector& a, const model::JointVector& b, double fraction) const {
  return scene_->isFree(a + fraction * (b - a), jaw_);
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  // s1 is valid (OMPL's contract); s2 first, then the states between in bisection order.
  const model::JointVector a = toJoints(s1, dof_), b = toJoints(s2, dof_);
  if (!si_->satisfiesBounds(s2) || !scene_->isFree(b, jaw_)) {
    ++invalid_;
    return false;
  }
  const int n = steps(s1, s2);
  // Bisection order over k = 1 .. n-1 (as OMPL's DiscreteMotionValidator): the middle first, then
  // the middles of the halves, breadth first.
  std::queue<std::pair<int, int>> intervals;
  if (n > 1) intervals.emplace(1, n - 1);
  while (!intervals.empty()) {
    const auto [lo, hi] = intervals.front();
    intervals.pop();
    const int mid = (lo + hi) / 2;
    if (!free(a, b, static_cast<double>(mid) / n)) {
      ++invalid_;
      return false;
    }
    if (lo < mid) intervals.emplace(lo, mid - 1);
    if (mid < hi) intervals.emplace(mid + 1, hi);
  }
  ++valid_;
  return true;
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const {
  // In order from s1, so the last valid state is the one just before the first contact.
  const model::JointVector a = toJoints(s1, dof_), b = toJoints(s2, dof_);
  const int n = steps(s1, s2);
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    if (!free(a, b, f)) {
      lastValid.second = static_cast<double>(k - 1) / n;
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
      ++invalid_;
      return false;
    }
  }
  ++valid_;
  return true;
}

TipProjection::TipProjection(const ob::StateSpace* space, const model::ArmModel& arm) : ob::ProjectionEvaluator(space), arm_(arm) {}

void TipProjection::defaultCellSizes() { cellSizes_.assign(3, 0.05); }

void TipProjection::project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const {
  projection = model::tipPose(arm_, toJoints(state, arm_.dof())).translation();
}

std::shared_ptr<ompl::geometric::SimpleSetup> makeSetup(const PlanningProblem& problem) {
  const model::ArmModel& arm = problem.scene->model().arm();
  // Cleared before it is deleted: OMPL 1.5's LazyPRM (and LazyPRMstar) frees its roadmap's states
  // in clear() but not in its destructor, so every plan leaked them (ompl/ompl#833, CVE-2021-41490,
  // fixed after Debian's 1.5.2); for every other planner clear() is what its destructor does.
  std::shared_ptr<ompl::geometric::SimpleSetup> setup(new ompl::geometric::SimpleSetup(makeArmSpace(arm)),
                                                      [](ompl::geometric::SimpleSetup* s) {
                                                        s->clear();
                                                        delete s;
                                                      });
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, problem.scene, problem.jaw));
  si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, problem.scene, problem.jaw, problem.resolution));
  ob::ScopedState<> start(si);
  fromJoints(problem.start, start.get());
  setup->setStartState(start);
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (const auto& q : problem.goals) {
    ob::ScopedState<> g(si);
    fromJoints(q, g.get());
    goal->addState(g);
  }
  setup->setGoal(goal);
  return setup;
}

}  // namespace panelsim::planning
