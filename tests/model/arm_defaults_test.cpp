#include "model/arm_defaults.hpp"

#include <gtest/gtest.h>

#include "model/test_support.hpp"

using namespace panelsim;

namespace {
const model::ArmModel& arm6() {
  static const model::ArmModel arm =
      model::loadArmModel(test::sourceDir() / "worlds" / "robots" / "arm6.urdf", "arm_base", "tool", model::MeshPolicy::Skip);
  return arm;
}
}  // namespace

TEST(ArmDefaults, TorqueLimitsAreTheUrdfsEfforts) {
  // The ARM5E's URDF gives every joint an effort: the limits the worlds always had.
  EXPECT_EQ(model::defaultTorqueLimits(test::arm5e()), (std::vector<double>{60.0, 120.0, 80.0, 15.0}));
  const auto limits = model::defaultTorqueLimits(arm6());
  ASSERT_EQ(limits.size(), 6u);
  EXPECT_EQ(limits[0], 60.0);
  EXPECT_EQ(limits[3], 30.0);  // wrist_pitch
}

TEST(ArmDefaults, AJointWithoutAnEffortGetsTwiceItsHoldingTorque) {
  const model::ArmModel& arm = arm6();
  // wrist_yaw (effort 0) and wrist_roll (continuous, no <limit>) get the rule. By hand for
  // wrist_yaw: the palm, the tool frame and both jaws, each at its centre's distance from the
  // joint along the chain (the joint origins below wrist_yaw plus its centre of mass).
  const int yaw = 4, roll = 5;
  ASSERT_EQ(arm.armJoint(yaw).name, "wrist_yaw");
  ASSERT_EQ(arm.armJoint(yaw).maxEffort, 0.0);
  double load = 0.0;
  for (const char* name : {"palm", "jaw_lower", "jaw_upper"}) {
    const model::Link& link = arm.links[arm.linkIndex(name)];
    double reach = link.inertial.com.norm();
    for (int j = link.parentJoint; j != arm.armJoints[yaw]; j = arm.links[arm.joints[j].parentLink].parentJoint)
      reach += arm.joints[j].origin.translation().norm();
    load += link.inertial.mass * reach;
  }
  EXPECT_NEAR(model::holdingTorque(arm, yaw), 2.0 * 9.80665 * load, 1e-12);
  const auto limits = model::defaultTorqueLimits(arm);
  EXPECT_NEAR(limits[yaw], 2.0 * 9.80665 * load, 1e-12);
  EXPECT_GT(limits[yaw], 1.0);
  // The roll moves the same links, from its own origin: a little less.
  EXPECT_GT(limits[roll], 1.0);
  EXPECT_LT(limits[roll], limits[yaw]);
}

TEST(ArmDefaults, ConstantsReadFullScaleAtTheLimit) {
  const auto constants = model::defaultTorqueConstants({60.0, 15.0});
  EXPECT_EQ(constants, (std::vector<double>{8.0, 2.0}));  // 7.5 A at each limit
}

TEST(ArmDefaults, PreferredPostureIsTheMiddleOfTheLimits) {
  const auto q = model::defaultPreferredPosture(arm6());
  ASSERT_EQ(q.size(), 6u);
  EXPECT_NEAR(q[1], 0.5 * 1.58665, 1e-12);
  EXPECT_EQ(q[3], 0.0);  // ±1.5
  EXPECT_EQ(q[5], 0.0);  // continuous: no limits
}

TEST(ArmDefaults, CompletingASpecSizesEveryPerJointKeyToTheArm) {
  model::WorldSpec spec;
  model::completeArmDefaults(spec, arm6());
  EXPECT_EQ(spec.arm.torqueLimit.size(), 6u);
  EXPECT_EQ(spec.arm.torqueConstant.size(), 6u);
  EXPECT_EQ(spec.arm.encoders.offset, std::vector<double>(6, 0.0));
  EXPECT_EQ(spec.arm.encoders.drift, std::vector<double>(6, 0.0));
  EXPECT_EQ(spec.controller.preferredPosture.size(), 6u);
  EXPECT_TRUE(spec.tasks.valve.initialPosture.empty());  // no default for another arm
  // What a spec gives is kept.
  model::WorldSpec given;
  given.arm.torqueLimit = {1, 2, 3, 4, 5, 6};
  model::completeArmDefaults(given, arm6());
  EXPECT_EQ(given.arm.torqueLimit, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_NEAR(given.arm.torqueConstant[5], 6.0 / 7.5, 1e-15);
}

TEST(ArmDefaults, TheJointCountSaysWhereItComesFrom) {
  const std::string s = model::jointCountSource(arm6());
  EXPECT_EQ(s.substr(0, 39), "6 moving joints from 'arm_base' to 'too");
  EXPECT_NE(s.find("arm6.urdf"), std::string::npos) << s;
}

TEST(ArmDefaults, TheUwsimArmGetsItsEffortsAndTheRuleForItsUnlimitedWrist) {
  const auto uwsim = test::sourceDir() / ".." / "shared" / "external" / "uwsim" / "g500ARM5.urdf";
  if (!std::filesystem::exists(uwsim)) GTEST_SKIP() << "no " << uwsim;
  const model::ArmModel arm = model::loadArmModel(uwsim, "kinematic_base", "end_effector", model::MeshPolicy::Skip);
  ASSERT_EQ(arm.dof(), 4);
  const auto limits = model::defaultTorqueLimits(arm);
  // Slew, shoulder and elbow write effort 1000; JawRotate is continuous without a <limit>.
  EXPECT_EQ(limits[0], 1000.0);
  EXPECT_EQ(limits[2], 1000.0);
  EXPECT_EQ(limits[3], model::holdingTorque(arm, 3));
  EXPECT_GE(limits[3], 1.0);
}
