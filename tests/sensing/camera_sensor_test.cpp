// The camera sensor forms corners with the true camera and markers and solves poses as the robot
// does, with the calibrated camera and the markers' drawn sizes: a deviation of either shows in
// the detected pose by its closed form.
#include "sensing/camera_sensor.hpp"

#include <gtest/gtest.h>

#include "sensing/test_support.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> idealWorld(const model::DeviationSpec& deviations) {
  model::VisionSpec vision;
  vision.mode = model::VisionMode::Ideal;
  return test::singleMarkerWorld(vision, 0.05, deviations);
}

model::MarkerDetection detectAt(const model::World& world, const core::Pose& cMm) {
  sensing::CameraSensor sensor(std::make_shared<const model::World>(world), "arm_camera", 1);
  const auto seen = sensor.observe(test::markerAt(world, sensor.camera(), cMm));
  EXPECT_EQ(seen.size(), 1u);
  return seen.empty() ? model::MarkerDetection{} : seen.front();
}

}  // namespace

TEST(CameraSensor, AMarkerLargerThanDrawnIsSeenNearerByTheRatioOfTheSizes) {
  // An image of a marker of side s at t is the image of one of side s' at t·s'/s: the pose solver,
  // assuming the drawn 50 mm, finds the true 60 mm marker at 50/60 of its distance, same rotation.
  model::DeviationSpec d;
  d.markers["gripper"].size = 0.01;
  const auto world = idealWorld(d);
  const sensing::Camera camera(*world, world->spec.cameras.front());
  const core::Pose cMm = test::viewPose(camera, 260, 200, 0.6, 0.4, 0.5, 0.2);
  const model::MarkerDetection seen = detectAt(*world, cMm);
  EXPECT_LT((seen.cMm.translation() - cMm.translation() * (0.05 / 0.06)).norm(), 1e-4);
  EXPECT_LT(core::rotationAngleBetween(seen.cMm.linear(), cMm.linear()), 1e-3);
}

TEST(CameraSensor, AFocalLengthLongerThanCalibratedSeesAFaceOnMarkerNearer) {
  // A marker parallel to the image plane at depth z, imaged with focal lengths 3% long and solved
  // with the calibrated ones: its x and y are found where they are, its depth at z / 1.03.
  model::DeviationSpec d;
  d.cameras["arm_camera"].focal = 0.03;
  const auto world = idealWorld(d);
  core::Mat3 R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // the marker's face toward the camera
  const core::Pose cMm = core::poseFromRt(R, core::Vec3(0.05, -0.03, 0.6));
  const model::MarkerDetection seen = detectAt(*world, cMm);
  EXPECT_LT((seen.cMm.translation() - core::Vec3(0.05, -0.03, 0.6 / 1.03)).norm(), 1e-4);
  EXPECT_LT(core::rotationAngleBetween(seen.cMm.linear(), R), 1e-3);
}

TEST(CameraSensor, WithoutDeviationsItSolvesWithTheTrueCamera) {
  const auto world = idealWorld({});
  const sensing::Camera camera(*world, world->spec.cameras.front());
  const core::Pose cMm = test::viewPose(camera, 400, 300, 0.7, 0.3, 1.0, 0.5);
  const model::MarkerDetection seen = detectAt(*world, cMm);
  EXPECT_LT((seen.cMm.translation() - cMm.translation()).norm(), 1e-4);
}
