#include "sensing/camera.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "core/error.hpp"
#include "core/random.hpp"
#include "sensing/test_support.hpp"

using namespace panelsim;

TEST(Camera, ProjectsLikeOpenCv) {
  model::CameraSpec spec = test::defaultWorld()->spec.cameras.front();
  spec.distortion = {-0.21, 0.08, 0.001, -0.002, 0.01, 0.02, -0.01, 0.005};
  const sensing::Camera camera(*test::defaultWorld(), spec);
  core::RandomStream rng(4, "points");
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(rng.uniform(-0.5, 0.5), rng.uniform(-0.4, 0.4), rng.uniform(0.3, 2.0));
  std::vector<cv::Point2d> ours, theirs;
  camera.project(points, ours);
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.K(), camera.distortion(), theirs);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT(cv::norm(ours[i] - theirs[i]), 1e-9);
}

TEST(Camera, MountsOnTheArmBaseOrTheVehicle) {
  const auto world = test::defaultWorld();
  model::CameraSpec spec = world->spec.cameras.front();
  const sensing::Camera onBase(*world, spec);
  EXPECT_TRUE(onBase.aMc().isApprox(world->spec.arm.aMb * spec.pose));
  spec.mount = model::CameraMount::Vehicle;
  const sensing::Camera onVehicle(*world, spec);
  EXPECT_TRUE(onVehicle.aMc().isApprox(spec.pose));
  const core::Pose wMa = core::makePose({1, 2, 3}, {0.1, 0.2, 0.3});
  EXPECT_TRUE(onVehicle.wMc(wMa).isApprox(wMa * spec.pose));
  EXPECT_THROW(sensing::findCamera(*world, "nope"), core::InputError);
}
