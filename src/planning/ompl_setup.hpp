#pragma once
// The arm's planning problem in OMPL's terms. Internal to the planning layer: no OMPL type
// appears in the headers other layers include.
//  - Space: one real coordinate per arm joint, bounded by the joint's limits (named as in the URDF).
//  - Validity: Scene::isFree with the jaw fixed; clearance from Scene::clearance (exact FCL
//    distances), so OMPL's path clearance and clearance objectives use real distances.
//  - Motion validation: the resolution bound of motion.hpp (n = ceil(D / resolution) states per
//    motion), checked in bisection order, which finds a blocked motion sooner than a sweep.
//  - Projection (KPIECE, SBL, EST's grid, STRIDE): the tool position in the base frame, on a 5 cm
//    grid: workspace cells say more about an arm's progress than random joint combinations.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>

#include <atomic>
#include <memory>

#include "planning/problem.hpp"

namespace panelsim::planning {

ompl::base::StateSpacePtr makeArmSpace(const model::ArmModel& arm);

model::JointVector toJoints(const ompl::base::State* state, int dof);
void fromJoints(const model::JointVector& q, ompl::base::State* state);

class ArmValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ArmValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, double jaw);
  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const Scene> scene_;
  double jaw_;
  int dof_;
};

class ArmMotionValidator : public ompl::base::MotionValidator {
 public:
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, double jaw, double resolution);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2, std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  int steps(const ompl::base::State* s1, const ompl::base::State* s2) const;
  bool free(const model::JointVector& a, const model::JointVector& b, double fraction) const;

  std::shared_ptr<const Scene> scene_;
  double jaw_;
  double resolution_;
  int dof_;
};

class TipProjection : public ompl::base::ProjectionEvaluator {
 public:
  TipProjection(const ompl::base::StateSpace* space, const model::ArmModel& arm);
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override;
  void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override;

 private:
  const model::ArmModel& arm_;
};

// A SimpleSetup for the problem: the space, checker, motion validator, the start, and the goal
// region as ompl::base::GoalStates holding every goal state. No planner is set.
std::shared_ptr<ompl::geometric::SimpleSetup> makeSetup(const PlanningProblem& problem);

}  // namespace panelsim::planning
