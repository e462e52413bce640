// The deviations: section: the truth is the file's nominal scene with them applied, the robot's
// model is the nominal scene, and each deviation moves exactly what it names, by its closed form.
#include "model/deviations.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "model/kinematics.hpp"
#include "model/test_support.hpp"
#include "model/world.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> tank(const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(test::sourceDir() / "worlds" / "tank.yaml", test::sourceDir(), overrides);
}

const model::MarkerSpec& marker(const std::vector<model::MarkerSpec>& markers, const std::string& name) {
  for (const auto& m : markers)
    if (m.name == name) return m;
  throw std::out_of_range(name);
}

double poseGap(const core::Pose& a, const core::Pose& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

}  // namespace

TEST(Deviations, WithoutAnyTheTruthIsTheFileAsTheRobotBelievesIt) {
  const auto w = tank();
  const model::RobotModel& r = *w->robot;
  EXPECT_EQ(poseGap(w->spec.panel.wMp, r.panel.wMp), 0.0);
  EXPECT_EQ(poseGap(w->pMo(model::Task::Valve), r.pMo(model::Task::Valve)), 0.0);
  EXPECT_EQ(poseGap(w->pMo(model::Task::HotStab), r.pMo(model::Task::HotStab)), 0.0);
  EXPECT_EQ(w->spec.panel.valve.range, r.panel.valveRange);
  ASSERT_EQ(w->spec.markers.size(), r.markers.size());
  for (std::size_t i = 0; i < r.markers.size(); ++i) {
    EXPECT_EQ(w->spec.markers[i].name, r.markers[i].name);
    EXPECT_EQ(poseGap(w->spec.markers[i].pose, r.markers[i].pose), 0.0);
    EXPECT_EQ(w->spec.markers[i].size, r.markers[i].size);
  }
  ASSERT_EQ(w->arm.joints.size(), r.arm.joints.size());
  for (std::size_t j = 0; j < r.arm.joints.size(); ++j) EXPECT_EQ(poseGap(w->arm.joints[j].origin, r.arm.joints[j].origin), 0.0);
}

TEST(Deviations, EachMovesTheTruthByItsValueAndLeavesTheRobotsModelAsDrawn) {
  const auto nominal = tank();
  const auto w = tank({{"deviations.panel.pose", "{xyz: [0.01, 0, 0]}"},
                       {"deviations.panel.valve.pose", "{rpy: [0, 0, 5deg]}"},
                       {"deviations.panel.valve.range", "-0.1"},
                       {"deviations.panel.hotstab.pose.xyz.2", "0.004"},
                       {"deviations.markers.valve_marker.pose.xyz.1", "0.02"},
                       {"deviations.markers.gripper.size", "0.002"},
                       {"deviations.cameras.arm_camera", "{fx: 4, cy: -3, focal: 0.02, distortion: {0: 0.1}, pose: {rpy: [0, 0, 0.01]}}"}});
  const model::RobotModel& r = *w->robot;
  const auto translation = [](double x, double y, double z) { return core::makePose({x, y, z}, {0, 0, 0}); };
  // The truth: nominal · deviation for poses, nominal + deviation for the rest.
  EXPECT_LT(poseGap(w->spec.panel.wMp, nominal->spec.panel.wMp * translation(0.01, 0, 0)), 1e-15);
  EXPECT_LT(poseGap(w->pMo(model::Task::Valve), nominal->pMo(model::Task::Valve) * core::makePose({0, 0, 0}, {0, 0, 5.0 * M_PI / 180.0})), 1e-15);
  EXPECT_LT(poseGap(w->pMo(model::Task::HotStab), nominal->pMo(model::Task::HotStab) * translation(0, 0, 0.004)), 1e-15);
  EXPECT_DOUBLE_EQ(w->spec.panel.valve.range, nominal->spec.panel.valve.range - 0.1);
  EXPECT_LT(poseGap(marker(w->spec.markers, "valve_marker").pose, marker(nominal->spec.markers, "valve_marker").pose * translation(0, 0.02, 0)), 1e-15);
  EXPECT_DOUBLE_EQ(marker(w->spec.markers, "gripper").size, 0.082);
  const model::CameraSpec& c = w->spec.cameras.front();
  const model::CameraSpec& n = nominal->spec.cameras.front();
  EXPECT_DOUBLE_EQ(c.fx, (n.fx + 4.0) * 1.02);
  EXPECT_DOUBLE_EQ(c.fy, n.fy * 1.02);
  EXPECT_DOUBLE_EQ(c.cx, n.cx);
  EXPECT_DOUBLE_EQ(c.cy, n.cy - 3.0);
  EXPECT_DOUBLE_EQ(c.distortion[0], 0.1);
  EXPECT_DOUBLE_EQ(c.distortion[1], 0.0);
  EXPECT_LT(poseGap(c.pose, n.pose * core::makePose({0, 0, 0}, {0, 0, 0.01})), 1e-15);
  // The robot's model: the file's nominal scene, untouched.
  EXPECT_EQ(poseGap(r.panel.wMp, nominal->spec.panel.wMp), 0.0);
  EXPECT_EQ(poseGap(r.pMo(model::Task::Valve), nominal->pMo(model::Task::Valve)), 0.0);
  EXPECT_EQ(r.panel.valveRange, nominal->spec.panel.valve.range);
  EXPECT_EQ(poseGap(marker(r.markers, "valve_marker").pose, marker(nominal->spec.markers, "valve_marker").pose), 0.0);
  EXPECT_EQ(marker(r.markers, "gripper").size, 0.08);
  EXPECT_EQ(r.cameras.front().fx, n.fx);
  EXPECT_EQ(r.cameras.front().distortion[0], 0.0);
  // And the deviations are kept, as applied, for reports.
  EXPECT_DOUBLE_EQ(w->deviations.markers.at("valve_marker").pose.translation().y(), 0.02);
}

TEST(Deviations, AJointOriginOffMovesTheTipByTheOffsetTurnedIntoTheBase) {
  // Elbow's origin 3 mm off along its own x (the upper arm that long): the tip moves by that
  // offset expressed in the base frame through the joint's frame at q, bM(part2)·origin.
  const core::Vec3 delta(0.003, 0.0, 0.0);
  const auto w = tank({{"deviations.arm.joints.Elbow.origin.xyz.0", "0.003"}});
  const model::ArmModel& designed = w->robot->arm;
  const model::ArmModel& built = w->arm;
  const model::Joint& elbow = designed.joints[designed.jointIndex("Elbow")];
  for (const auto& q : {designed.lowerLimits(), designed.upperLimits(), w->initialArmPosture(model::Task::Valve)}) {
    const core::Pose bMjoint = model::linkPose(designed, q, 0.0, elbow.parentLink) * elbow.origin;
    const core::Vec3 shift = model::tipPose(built, q).translation() - model::tipPose(designed, q).translation();
    EXPECT_LT((shift - bMjoint.linear() * delta).norm(), 1e-12);
    EXPECT_NEAR(shift.norm(), 0.003, 1e-12);
  }
}

TEST(Deviations, AJointZeroOffIsTheArmAtAnotherAngleOfThatJoint) {
  const auto w = tank({{"deviations.arm.joints.Shoulder.zero", "0.01"}});
  const model::ArmModel& designed = w->robot->arm;
  model::JointVector q = w->initialArmPosture(model::Task::Valve), turned = q;
  turned[1] += 0.01;
  EXPECT_LT(poseGap(model::tipPose(w->arm, q), model::tipPose(designed, turned)), 1e-12);
  EXPECT_GT(poseGap(model::tipPose(w->arm, q), model::tipPose(designed, q)), 1e-3);
}

TEST(Deviations, AComponentOfAPoseNoFileWritesIsAKeyOfItsOwn) {
  // panel.pose.rpy.2 (the panel's yaw) and one component of a marker's deviation.
  const auto w = tank({{"panel.pose.rpy.2", "-1.4"}, {"deviations.markers.valve_marker.pose.xyz.1", "0.02"}});
  const core::Pose wMp = core::makePose({1.07, 0.05, -0.9}, {M_PI / 2, 0.0, -1.4});
  EXPECT_LT(poseGap(w->robot->panel.wMp, wMp), 1e-12);
  EXPECT_LT(poseGap(w->spec.panel.wMp, wMp), 1e-12);
  EXPECT_EQ(w->deviations.markers.at("valve_marker").pose.translation(), core::Vec3(0.0, 0.02, 0.0));
}

TEST(Deviations, AWorldBuiltInCodeRefusesANameItDoesNotHave) {
  model::DeviationSpec d;
  d.markers["no_such_marker"].size = 0.001;
  EXPECT_THROW(model::compileWorld(model::defaultWorldSpec(test::sourceDir()), d), core::InputError);
  model::DeviationSpec j;
  j.joints["Knee"].zero = 0.1;
  EXPECT_THROW(model::compileWorld(model::defaultWorldSpec(test::sourceDir()), j), core::InputError);
}

TEST(Deviations, AnOverrideThatBreaksARuleIsLocatedAtTheOverride) {
  try {
    tank({{"deviations.markers.valve_marker.pose.xyz.1", "nan"}});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "override deviations.markers.valve_marker.pose.xyz.1=nan: deviations.markers.valve_marker.pose.xyz: "
                                     "must be a finite number, got nan");
  }
}
