#include "control/cartesian_controller.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "model/kinematics.hpp"

using namespace panelsim;

namespace {
const model::ArmModel& arm() {
  static const model::ArmModel a =
      model::loadArmModel(std::string(PANELSIM_SOURCE_DIR) + "/worlds/robots/arm5e.urdf", "kinematic_base", "end_effector");
  return a;
}
model::JointVector joints(double a, double b, double c, double d) {
  model::JointVector q(4);
  q << a, b, c, d;
  return q;
}
// Integrates the commanded velocities exactly (a perfect arm): the controller's own behaviour.
struct ServoRun {
  model::JointVector q;
  double time = 0.0;
  bool reached = false;
  double worstLateral = 0.0;  // m off the straight line from start to target
};
ServoRun servo(const control::CartesianController& c, model::JointVector q, const core::Vec3& target, double roll, double dt = 0.02,
          double limit = 30.0) {
  ServoRun r;
  const core::Vec3 start = model::tipPose(arm(), q).translation();
  const core::Vec3 line = (target - start).normalized();
  for (; r.time < limit; r.time += dt) {
    const control::CartesianStep s = c.step(q, target, roll);
    const core::Vec3 p = model::tipPose(arm(), q).translation();
    const core::Vec3 off = (p - start) - (p - start).dot(line) * line;
    r.worstLateral = std::max(r.worstLateral, off.norm());
    if (s.reached) {
      r.reached = true;
      break;
    }
    q += s.qdot * dt;
  }
  r.q = q;
  return r;
}
}  // namespace

TEST(CartesianController, ConvergesAlongAStraightLine) {
  control::CartesianGains gains = control::CartesianGains::of({});
  gains.tolerance = 0.001;
  const control::CartesianController c(arm(), gains, joints(0, 0.78, 0.78, 1.57));
  const model::JointVector start = joints(0.0, 1.0, 1.4, 0.0);
  const core::Vec3 target = model::tipPose(arm(), joints(0.25, 1.2, 1.39, 0.0)).translation();
  const ServoRun r = servo(c, start, target, 0.0);
  ASSERT_TRUE(r.reached);
  EXPECT_LT((model::tipPose(arm(), r.q).translation() - target).norm(), 0.001);
  EXPECT_LT(r.worstLateral, 0.01) << "resolved-rate motion follows the line";
  EXPECT_NEAR(r.q[3], 0.0, 1e-3) << "the wrist is held";
}

TEST(CartesianController, ErrorDecaysAtTheGain) {
  // First-order decay: after 1/gain seconds the distance is about e^-1 of the start.
  control::CartesianGains gains = control::CartesianGains::of({});
  gains.maxJointVelocity = 10.0;  // no saturation in this check
  gains.tolerance = 1e-4;
  const control::CartesianController c(arm(), gains, joints(0, 0.78, 0.78, 1.57));
  model::JointVector q = joints(0.1, 1.1, 1.3, 0.0);
  const core::Vec3 target = model::tipPose(arm(), joints(0.12, 1.15, 1.28, 0.0)).translation();
  const double d0 = (model::tipPose(arm(), q).translation() - target).norm();
  const double dt = 0.001;
  for (double t = 0; t < 1.0 / gains.gain; t += dt) q += c.step(q, target, 0.0).qdot * dt;
  const double d1 = (model::tipPose(arm(), q).translation() - target).norm();
  EXPECT_NEAR(d1 / d0, std::exp(-1.0), 0.02);
}

TEST(CartesianController, RespectsSpeedAndLimits) {
  control::CartesianGains gains = control::CartesianGains::of({});
  const control::CartesianController c(arm(), gains, joints(0, 0.78, 0.78, 1.57));
  core::RandomStream rng(5, "cartesian");
  for (int i = 0; i < 200; ++i) {
    model::JointVector q(4);
    for (int k = 0; k < 4; ++k) q[k] = rng.uniform(arm().armJoint(k).lower, arm().armJoint(k).upper);
    const core::Vec3 target(rng.uniform(-0.6, 0.2), rng.uniform(-0.5, 0.5), rng.uniform(0.2, 0.9));
    const control::CartesianStep s = c.step(q, target, 0.0);
    EXPECT_LE(s.qdot.cwiseAbs().maxCoeff(), gains.maxJointVelocity + 1e-12);
    for (int k = 0; k < 4; ++k) {
      const auto& j = arm().armJoint(k);
      if (q[k] <= j.lower + gains.limitMargin) {
        EXPECT_GE(s.qdot[k], 0.0);
      }
      if (q[k] >= j.upper - gains.limitMargin) {
        EXPECT_LE(s.qdot[k], 0.0);
      }
    }
  }
}

TEST(CartesianController, AnUnreachableTargetIsNeverReached) {
  const control::CartesianController c(arm(), {}, joints(0, 0.78, 0.78, 1.57));
  const ServoRun r = servo(c, joints(0, 1.0, 1.4, 0), core::Vec3(-1.5, 0, 0.5), 0.0, 0.02, 20.0);
  EXPECT_FALSE(r.reached);
  EXPECT_TRUE(arm().withinLimits(r.q, 0.05));
}

TEST(CartesianController, OnARedundantArmThePosturePullDoesNotMoveTheTool) {
  // A 6-joint arm under the 4-D task (tool position, last joint's roll) has a 2-D null space. At
  // the target, away from the preferred posture, the pull moves the joints and not the tool: a
  // pull through the damped inverse instead leaks d²(AᵀA + d²I)⁻¹·pull into the task, of the
  // order of 0.1 mm/s of the tool here, and held the arm short of its waypoint in whole trials.
  static const model::ArmModel arm6 =
      model::loadArmModel(std::string(PANELSIM_SOURCE_DIR) + "/worlds/robots/arm6.urdf", "arm_base", "tool");
  ASSERT_EQ(arm6.dof(), 6);
  control::CartesianGains gains = control::CartesianGains::of({});
  gains.maxJointVelocity = 10.0;  // no saturation in this check
  model::JointVector preferred(6), q(6);
  for (int k = 0; k < 6; ++k) {
    const auto& j = arm6.armJoint(k);
    preferred[k] = std::isfinite(j.lower) && std::isfinite(j.upper) ? 0.5 * (j.lower + j.upper) : 0.0;  // the roll is continuous
    q[k] = preferred[k] + 0.2;
  }
  ASSERT_TRUE(arm6.withinLimits(q));
  const control::CartesianController c(arm6, gains, preferred);
  const core::Vec3 target = model::tipPose(arm6, q).translation();
  const model::JointVector qdot = c.step(q, target, q[5]).qdot;
  EXPECT_GT(qdot.norm(), 0.05) << "the pull moves the joints";
  const core::Vec3 toolVelocity = model::tipJacobian(arm6, q).topRows<3>() * qdot;
  EXPECT_LT(toolVelocity.norm(), 1e-9) << "and not the tool";
  EXPECT_NEAR(qdot[5], 0.0, 1e-9) << "nor the wrist's roll";
}
