#include "core/frames.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"

using namespace panelsim::core;

TEST(Frames, RpyRoundTrip) {
  RandomStream r(1, "rpy");
  for (int i = 0; i < 1000; ++i) {
    const Vec3 rpy(r.uniform(-3.1, 3.1), r.uniform(-1.5, 1.5), r.uniform(-3.1, 3.1));
    const Mat3 R = rotationFromRpy(rpy);
    EXPECT_LT((rotationFromRpy(rpyFromRotation(R)) - R).norm(), 1e-12);
  }
}

TEST(Frames, UrdfConventionIsFixedAxesXYZ) {
  // URDF's rpy: roll about x first, then pitch about y, then yaw about z, all fixed axes.
  const Mat3 R = rotationFromRpy({M_PI / 2, 0, 0});
  EXPECT_LT((R * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-12);
  const Mat3 Y = rotationFromRpy({0, 0, M_PI / 2});
  EXPECT_LT((Y * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-12);
}

TEST(Frames, CompositionFollowsTheNames) {
  // aMb * bMc = aMc and aMb maps b coordinates to a coordinates.
  const Pose aMb = makePose({1, 0, 0}, {0, 0, M_PI / 2});
  const Pose bMc = makePose({0, 2, 0}, {0, 0, 0});
  const Pose aMc = aMb * bMc;
  EXPECT_LT((aMc.translation() - Vec3(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((aMb * Vec3(1, 0, 0) - Vec3(1, 1, 0)).norm(), 1e-12);
}

TEST(Frames, AngleBetweenAndLog) {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_NEAR(rotationAngleBetween(Mat3::Identity(), R), 0.3, 1e-12);
  EXPECT_NEAR(rotationLog(R).norm(), 0.3, 1e-12);
}
