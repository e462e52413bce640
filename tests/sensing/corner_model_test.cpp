#include "sensing/corner_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sensing/camera_sensor.hpp"
#include "sensing/test_support.hpp"

using namespace panelsim;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Survey {
  std::vector<double> position, rotation;  // errors of the detections
  int total = 0;
  double rate() const { return double(position.size()) / total; }
};

// Pose errors of one mode at one range over random view angles (0–60°), image positions and spins.
// The same poses for every mode (the pose stream does not depend on the mode).
Survey survey(model::VisionMode mode, double range, int samples) {
  const auto world = test::singleMarkerWorld();
  sensing::CameraSensor sensor(world, "arm_camera", 11);
  sensor.setMode(mode);
  core::RandomStream rng(5, "survey poses");
  Survey s;
  for (int k = 0; k < samples; ++k) {
    const double u = rng.uniform(160, 480), v = rng.uniform(120, 360), angle = rng.uniform(0.0, 60.0) * M_PI / 180.0;
    const core::Pose cMm = test::viewPose(sensor.camera(), u, v, range, angle, rng.uniform(0, 2 * M_PI), rng.uniform(0, 2 * M_PI));
    model::TrueState state = test::markerAt(*world, sensor.camera(), cMm);
    state.time = k * 10.0;  // every sample on its own: no continuity
    const auto detections = sensor.observe(state);
    ++s.total;
    if (detections.empty()) continue;
    s.position.push_back((detections.front().cMm.translation() - cMm.translation()).norm());
    s.rotation.push_back(core::rotationAngleBetween(detections.front().cMm.linear(), cMm.linear()));
  }
  return s;
}

}  // namespace

// The corners mode's bias and noise are calibrated so that its pose errors have the statistics of
// image mode's (render + detect), for the default 50 mm gripper marker in the default water.
TEST(CornerModel, AgreesWithImageModeOverRangesAndViewAngles) {
  for (double range : {0.3, 0.5, 0.7, 0.9, 1.1, 1.3, 1.5}) {
    const Survey image = survey(model::VisionMode::Image, range, 100);
    const Survey corners = survey(model::VisionMode::Corners, range, 100);
    std::printf("%.1f m: detected image %.2f corners %.2f; median position %.1f / %.1f mm, rotation %.2f / %.2f deg\n", range, image.rate(),
                corners.rate(), 1e3 * median(image.position), 1e3 * median(corners.position), median(image.rotation) * 180 / M_PI,
                median(corners.rotation) * 180 / M_PI);
    EXPECT_NEAR(corners.rate(), image.rate(), 0.2) << range << " m";
    if (image.rate() < 0.5) continue;  // too few detections for statistics
    EXPECT_NEAR(median(corners.position) / median(image.position), 1.0, 0.25) << range << " m";
    EXPECT_NEAR(median(corners.rotation) / median(image.rotation), 1.0, 0.25) << range << " m";
  }
}

TEST(CornerModel, IdealModeIsExact) {
  const auto world = test::singleMarkerWorld();
  sensing::CameraSensor sensor(world, "arm_camera", 3);
  sensor.setMode(model::VisionMode::Ideal);
  const core::Pose cMm = test::viewPose(sensor.camera(), 300, 200, 0.8, 0.5, 0.3, 0.2);
  const auto d = sensor.observe(test::markerAt(*world, sensor.camera(), cMm));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_LT((d[0].cMm.translation() - cMm.translation()).norm(), 1e-6);
  EXPECT_LT(core::rotationAngleBetween(d[0].cMm.linear(), cMm.linear()), 1e-5);
}

TEST(CornerModel, LeavesOutMarkersThatCannotBeSeen) {
  const auto world = test::singleMarkerWorld();
  sensing::CameraSensor sensor(world, "arm_camera", 3);
  sensor.setMode(model::VisionMode::Ideal);
  const auto seen = [&](const core::Pose& cMm) { return !sensor.observe(test::markerAt(*world, sensor.camera(), cMm)).empty(); };
  // (Exactly face-on, OpenCV 4.6's IPPE_SQUARE returns a wrong pose with a large reprojection
  // error, which is then rejected; a real view is never exact.)
  EXPECT_TRUE(seen(test::viewPose(sensor.camera(), 320, 240, 0.8, 0.01, 0.0, 0.0)));
  EXPECT_FALSE(seen(test::viewPose(sensor.camera(), 320, 240, 0.8, M_PI, 0.0, 0.0)));   // its back
  EXPECT_FALSE(seen(test::viewPose(sensor.camera(), 320, 240, 0.8, 1.4, 0.0, 0.0)));     // 80°: too oblique
  EXPECT_FALSE(seen(test::viewPose(sensor.camera(), 636, 240, 0.8, 0.01, 0.0, 0.0)));     // partly outside
  EXPECT_FALSE(seen(test::viewPose(sensor.camera(), 320, 240, 2.0, 0.01, 0.0, 0.0)));     // too small
}
