#include "sensing/marker_pose.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/random.hpp"
#include "sensing/test_support.hpp"

using namespace panelsim;

namespace {

// Noisy corners of a small, distant, nearly face-on marker: the two IPPE solutions then fit
// about equally well, and picking by reprojection error alone flips the tilt at random.
sensing::MarkerCorners noisyCorners(const sensing::Camera& camera, const core::Pose& cMm, double size, core::RandomStream& rng,
                                    double sigma = 0.3) {
  std::vector<cv::Point3d> cP;
  for (const auto& p : sensing::markerCorners(size)) {
    const core::Vec3 c = cMm * p;
    cP.emplace_back(c.x(), c.y(), c.z());
  }
  std::vector<cv::Point2d> px;
  camera.project(cP, px);
  sensing::MarkerCorners corners;
  for (int k = 0; k < 4; ++k) corners[k] = cv::Point2f(float(px[k].x + rng.normal(0, sigma)), float(px[k].y + rng.normal(0, sigma)));
  return corners;
}

}  // namespace

TEST(MarkerPose, ContinuityCatchesTheAmbiguityFlip) {
  const auto world = test::singleMarkerWorld();
  const sensing::MarkerSet markers(*world);
  const sensing::Camera camera(*world, world->spec.cameras.front());
  const core::Pose cMm = test::viewPose(camera, 330, 250, 1.0, 20.0 * M_PI / 180, 0.7, 0.3);
  core::RandomStream rng(8, "corners");
  model::DetectorSpec detector;
  // A wrong choice: the chosen solution is farther from the truth than the other one.
  const auto wrong = [&](const model::MarkerDetection& d) {
    return core::rotationAngleBetween(d.cMm.linear(), cMm.linear()) > core::rotationAngleBetween(d.cMmAlternative.linear(), cMm.linear());
  };
  int flipsAlone = 0, flipsWithContinuity = 0, ambiguous = 0;
  sensing::MarkerPoseEstimator tracked(markers, camera, detector);
  // The first view is clean (exact corners), so the tracker starts on the right solution.
  ASSERT_TRUE(tracked.estimate(0, noisyCorners(camera, cMm, 0.05, rng, 0.0), 0.0));
  for (int k = 1; k < 300; ++k) {
    const sensing::MarkerCorners corners = noisyCorners(camera, cMm, 0.05, rng, 0.25);
    sensing::MarkerPoseEstimator alone(markers, camera, detector);  // no history
    const auto a = alone.estimate(0, corners, 0.1 * k);
    const auto t = tracked.estimate(0, corners, 0.1 * k);
    if (!a || !t) continue;
    ambiguous += tracked.lastChoice() == sensing::AmbiguityChoice::Continuity;
    flipsAlone += wrong(*a);
    flipsWithContinuity += wrong(*t);
  }
  std::printf("%d ambiguous of 299; wrong choices: %d by reprojection error alone, %d with continuity\n", ambiguous, flipsAlone, flipsWithContinuity);
  EXPECT_GT(ambiguous, 50);
  EXPECT_GT(flipsAlone, 20);
  EXPECT_EQ(flipsWithContinuity, 0);
}

TEST(MarkerPose, RejectsLargeReprojectionErrors) {
  const auto world = test::singleMarkerWorld();
  const sensing::MarkerSet markers(*world);
  const sensing::Camera camera(*world, world->spec.cameras.front());
  sensing::MarkerPoseEstimator estimator(markers, camera, world->spec.vision.detector);
  core::RandomStream rng(1, "corners");
  sensing::MarkerCorners corners = noisyCorners(camera, test::viewPose(camera, 320, 240, 0.6, 0.3, 0, 0), 0.05, rng);
  ASSERT_TRUE(estimator.estimate(0, corners, 0.0));
  corners[2] += cv::Point2f(12.0f, -8.0f);  // no square looks like this
  EXPECT_FALSE(estimator.estimate(0, corners, 1.0));
}
