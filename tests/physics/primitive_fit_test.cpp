// Boxes and cylinders recovered from their vertices at arbitrary poses, and what must stay a hull.
#include "physics/primitive_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

using namespace panelsim;

namespace {

constexpr double kTolerance = 1e-5;

core::Pose randomPose(core::RandomStream& rng) {
  const core::Vec3 axis = core::Vec3(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)).normalized();
  return core::Pose(Eigen::Translation3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) *
                    Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), axis));
}

// The corners of a box of half extents h centred at M, in a scrambled order.
std::vector<core::Vec3> boxCorners(const core::Pose& M, const core::Vec3& h) {
  std::vector<core::Vec3> out;
  for (int k : {5, 2, 7, 0, 3, 6, 1, 4}) out.push_back(M * core::Vec3((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z()));
  return out;
}

// A prism of n sides inscribed in a circle of radius r about M's z, from z0 to z1 (as the
// generator writes a cylinder, optionally with its cap centres).
std::vector<core::Vec3> cylinderPoints(const core::Pose& M, double r, double z0, double z1, int n, bool centres) {
  std::vector<core::Vec3> out;
  for (double z : {z0, z1})
    for (int k = 0; k < n; ++k) out.push_back(M * core::Vec3(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), z));
  if (centres) out.push_back(M * core::Vec3(0, 0, z0)), out.push_back(M * core::Vec3(0, 0, z1));
  return out;
}

// Candidate axes as a piece's triangle normals give them: a side's first, then a cap's.
std::vector<core::Vec3> capNormal(const core::Pose& M) { return {M.linear() * core::Vec3(1, 0.2, 0), -M.linear().col(2)}; }

}  // namespace

TEST(FitBox, RecoversAnOrientedBoxFromItsCornersInAnyOrder) {
  core::RandomStream rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const core::Pose M = randomPose(rng);
    // Every fifth a cube: no preferred axes.
    const core::Vec3 hh = trial % 5 == 0 ? core::Vec3(0.02, 0.02, 0.02)
                                         : core::Vec3(rng.uniform(0.003, 0.5), rng.uniform(0.003, 0.5), rng.uniform(0.003, 0.5));
    const auto fit = physics::fitBox(boxCorners(M, hh), kTolerance);
    ASSERT_TRUE(fit) << trial;
    EXPECT_NEAR(fit->mMb.linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((fit->mMb.translation() - M.translation()).norm(), 1e-12);
    // The same box: each fitted axis along one of M's, with that axis's half extent.
    for (int k = 0; k < 3; ++k) {
      const core::Vec3 along = (M.linear().transpose() * fit->mMb.linear().col(k)).cwiseAbs();
      int axis;
      EXPECT_NEAR(along.maxCoeff(&axis), 1.0, 1e-12);
      EXPECT_NEAR(fit->halfExtents[k], hh[axis], 1e-12);
    }
  }
}

TEST(FitBox, RejectsWhatIsNotABox) {
  const core::Pose M = core::Pose::Identity();
  std::vector<core::Vec3> sheared = boxCorners(M, {0.1, 0.2, 0.3});
  for (auto& p : sheared) p.x() += 0.1 * p.z();  // a parallelepiped
  EXPECT_FALSE(physics::fitBox(sheared, kTolerance));
  std::vector<core::Vec3> moved = boxCorners(M, {0.1, 0.2, 0.3});
  moved[3].y() += 1e-4;
  EXPECT_FALSE(physics::fitBox(moved, kTolerance));
  std::vector<core::Vec3> twice = boxCorners(M, {0.1, 0.2, 0.3});
  twice[1] = twice[2];
  EXPECT_FALSE(physics::fitBox(twice, kTolerance));
  std::vector<core::Vec3> tapered = boxCorners(M, {0.1, 0.2, 0.3});
  for (auto& p : tapered)
    if (p.z() > 0) p.head<2>() *= 0.5;  // a box frustum
  EXPECT_FALSE(physics::fitBox(tapered, kTolerance));
  EXPECT_TRUE(physics::fitBox(cylinderPoints(M, 0.1, 0, 1, 4, false), kTolerance));  // a square prism is a box
}

TEST(FitCylinder, RecoversTheCircleAGeneratedPrismIsInscribedIn) {
  core::RandomStream rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const core::Pose M = randomPose(rng);
    const double r = rng.uniform(0.005, 0.1), z0 = rng.uniform(-0.2, 0.1), z1 = z0 + rng.uniform(0.005, 0.3);
    const int n = 16 + trial % 20;
    const auto fit = physics::fitCylinder(cylinderPoints(M, r, z0, z1, n, trial % 2 == 0), capNormal(M), kTolerance);
    ASSERT_TRUE(fit) << trial;
    EXPECT_NEAR(fit->radius, r, 1e-12);
    EXPECT_NEAR(fit->halfLength, 0.5 * (z1 - z0), 1e-12);
    EXPECT_NEAR(std::abs(fit->mMc.linear().col(2).dot(M.linear().col(2))), 1.0, 1e-12);
    EXPECT_LT((fit->mMc.translation() - M * core::Vec3(0, 0, 0.5 * (z0 + z1))).norm(), 1e-12);
    EXPECT_NEAR(fit->mMc.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(FitCylinder, RejectsCoarsePrismsGapsOtherAxesAndOtherShapes) {
  const core::Pose M = core::Pose(Eigen::AngleAxisd(0.4, core::Vec3(1, 2, 3).normalized()));
  // 12 sides: flats 3.4% of the radius inside the circle.
  EXPECT_FALSE(physics::fitCylinder(cylinderPoints(M, 0.05, 0, 0.1, 12, true), capNormal(M), kTolerance));
  // No candidate along the axis.
  EXPECT_FALSE(physics::fitCylinder(cylinderPoints(M, 0.05, 0, 0.1, 24, true), {M.linear().col(0)}, kTolerance));
  // A cone frustum: the two circles differ.
  std::vector<core::Vec3> frustum = cylinderPoints(M, 0.05, 0, 0.1, 24, false);
  const std::vector<core::Vec3> smaller = cylinderPoints(M, 0.04, 0, 0.1, 24, false);
  std::copy(smaller.begin() + 24, smaller.end(), frustum.begin() + 24);
  EXPECT_FALSE(physics::fitCylinder(frustum, capNormal(M), kTolerance));
  // Half the rim missing: a wide gap.
  std::vector<core::Vec3> half;
  for (const auto& p : cylinderPoints(M, 0.05, 0, 0.1, 48, false))
    if ((M.inverse() * p).y() >= -1e-9) half.push_back(p);
  EXPECT_FALSE(physics::fitCylinder(half, capNormal(M), kTolerance));
  // A point off the caps.
  std::vector<core::Vec3> bump = cylinderPoints(M, 0.05, 0, 0.1, 24, false);
  bump.push_back(M * core::Vec3(0, 0, 0.05));
  EXPECT_FALSE(physics::fitCylinder(bump, capNormal(M), kTolerance));
}
