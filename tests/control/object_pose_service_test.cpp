#include "control/object_pose_service.hpp"

#include <gtest/gtest.h>

#include "control/test_support.hpp"
#include "control/visual_kinematic_controller.hpp"

using namespace panelsim;

namespace {

// An exact detection of the panel marker that locates `task`'s object, in the arm camera.
model::MarkerDetection objectMarker(const model::World& world, model::Task task) {
  for (const auto& k : world.spec.markers) {
    if (k.object != model::taskName(task)) continue;
    model::MarkerDetection d;
    d.marker = k.name;
    d.cMm = (world.wMb() * test::trueBMc(world)).inverse() * world.spec.panel.wMp * k.pose;
    return d;
  }
  return {};
}

}  // namespace

TEST(ObjectPoseService, LocatesTheObjectInTheBaseAndToolFrames) {
  const auto world = test::defaultWorld();
  control::VisualKinematicController vkc(world->robot);
  const model::JointVector q = world->initialArmPosture(model::Task::Valve);
  ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q, 0.0, model::JointVector::Zero(4), true)));
  control::ObjectPoseService service(world->robot);
  for (model::Task task : {model::Task::Valve, model::Task::HotStab}) {
    model::Measurements m = test::measure(*world, 1.0, q, 0.0, model::JointVector::Zero(4), false);
    m.detections.push_back(objectMarker(*world, task));
    EXPECT_FALSE(service.update(m, vkc.camera(), vkc.bMc(), vkc.joints()));  // not started
    service.start(task);
    ASSERT_TRUE(service.update(m, vkc.camera(), vkc.bMc(), vkc.joints()));
    const core::Pose bMo = world->bMo(task);
    EXPECT_LT((service.estimate()->bMo.translation() - bMo.translation()).norm(), 1e-9);
    EXPECT_LT(core::rotationAngleBetween(service.estimate()->bMo.linear(), bMo.linear()), 1e-9);
    const core::Pose eMo = model::tipPose(world->arm, q).inverse() * bMo;
    EXPECT_LT((service.estimate()->eMo.translation() - eMo.translation()).norm(), 1e-9);
    service.stop();
    m.time = 2.0;
    EXPECT_FALSE(service.update(m, vkc.camera(), vkc.bMc(), vkc.joints()));
    EXPECT_DOUBLE_EQ(service.estimate()->time, 1.0);  // the last estimate stays
  }
}

TEST(ObjectPoseService, IgnoresOtherMarkersAndCameras) {
  const auto world = test::defaultWorld();
  control::ObjectPoseService service(world->robot);
  service.start(model::Task::Valve);
  model::Measurements m = test::measure(*world, 1.0, world->initialArmPosture(model::Task::Valve), 0.0, model::JointVector::Zero(4), true);
  EXPECT_FALSE(service.update(m, "arm_camera", test::trueBMc(*world), m.encoders));  // only the gripper marker
  m.detections.push_back(objectMarker(*world, model::Task::Valve));
  EXPECT_FALSE(service.update(m, "other_camera", test::trueBMc(*world), m.encoders));
  EXPECT_FALSE(service.estimate().has_value());
}
