#include "model/ik.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "model/analytic_ik.hpp"
#include "model/kinematics.hpp"
#include "model/test_support.hpp"

using namespace panelsim;
using core::Vec3;

TEST(AnalyticIk, RecognisesTheArm5eShape) { EXPECT_TRUE(model::SlewPlanarIk::fromModel(test::arm5e()).has_value()); }

TEST(AnalyticIk, RoundTripsAndAgreesWithNumeric) {
  const auto& arm = test::arm5e();
  const auto ik = model::SlewPlanarIk::fromModel(arm);
  ASSERT_TRUE(ik);
  core::RandomStream rng(11, "ik");
  for (int i = 0; i < 1000; ++i) {
    const model::JointVector q = test::randomJoints(arm, rng);
    const Vec3 p = model::tipPose(arm, q).translation();
    const auto solutions = ik->solve(p, q[3]);
    ASSERT_FALSE(solutions.empty()) << "a reachable target had no analytic solution";
    bool foundOriginal = false;
    for (const auto& s : solutions) {
      EXPECT_TRUE(arm.withinLimits(s));
      EXPECT_LT((model::tipPose(arm, s).translation() - p).norm(), 1e-9);
      EXPECT_NEAR(s[3], q[3], 1e-12);
      foundOriginal = foundOriginal || (s - q).norm() < 1e-7;
    }
    EXPECT_TRUE(foundOriginal) << "the joints that made the target are one of its solutions";
    // The numeric solver reaches the same point (maybe on another branch).
    const model::IkResult numeric = model::solvePositionIkNumeric(arm, p, q[3], solutions.front());
    EXPECT_TRUE(numeric.solved());
    EXPECT_LT(numeric.positionError, 1e-6);
    EXPECT_TRUE(arm.withinLimits(numeric.q));
  }
}

TEST(NumericIk, RoundTripFromADistantSeed) {
  const auto& arm = test::arm5e();
  core::RandomStream rng(12, "numeric");
  model::JointVector start(4);
  start << 0.0, M_PI / 4, M_PI / 4, 0.0;  // the start of UJI's solver
  int solved = 0;
  for (int i = 0; i < 300; ++i) {
    const model::JointVector q = test::randomJoints(arm, rng);
    const Vec3 p = model::tipPose(arm, q).translation();
    const model::IkResult r = model::solvePositionIkNumeric(arm, p, q[3], start);
    if (r.solved()) {
      ++solved;
      EXPECT_LT((model::tipPose(arm, r.q).translation() - p).norm(), 1e-6);
      EXPECT_TRUE(arm.withinLimits(r.q));
    }
  }
  EXPECT_EQ(solved, 300) << "every reachable target must be found by the restarts";
}

TEST(Ik, OutOfReachIsAResult) {
  const auto& arm = test::arm5e();
  const auto ik = model::SlewPlanarIk::fromModel(arm);
  const Vec3 far(-2.0, 0.0, 0.5);
  EXPECT_TRUE(ik->solve(far, 0.0).empty());
  model::JointVector seed = model::JointVector::Zero(4);
  const model::IkResult r = model::solvePositionIkNumeric(arm, far, 0.0, seed);
  EXPECT_FALSE(r.solved());
  EXPECT_GT(r.positionError, 0.5);
  EXPECT_TRUE(arm.withinLimits(r.q));
  // Behind the arm, where the slew limits forbid it (slew would need about +π/2).
  const Vec3 side(0.0, -0.5, 0.5);
  EXPECT_TRUE(ik->solve(side, 0.0).empty());
  EXPECT_FALSE(model::solvePositionIkNumeric(arm, side, 0.0, seed).solved());
}

TEST(PoseIk, RecoversTheJointsOfAReachablePose) {
  const auto& arm = test::arm5e();
  const auto ik = model::SlewPlanarIk::fromModel(arm);
  core::RandomStream rng(13, "pose");
  for (int i = 0; i < 500; ++i) {
    // 0.01 rad inside the limits: the numeric solver can end pinned on a limit for a target
    // closer to it than that (see ik.hpp); the analytic one is exact there.
    model::JointVector q = test::randomJoints(arm, rng);
    q = q.array().max(arm.lowerLimits().array() + 0.01).min(arm.upperLimits().array() - 0.01).matrix();
    const core::Pose bMe = model::tipPose(arm, q);
    for (const model::SlewPlanarIk* analytic : {&*ik, static_cast<const model::SlewPlanarIk*>(nullptr)}) {
      const model::IkResult r = model::solvePoseIk(arm, bMe, q + model::JointVector::Constant(4, 0.05), analytic);
      ASSERT_TRUE(r.solved()) << (analytic ? "analytic" : "numeric") << " q " << q.transpose() << " got " << r.q.transpose()
                              << " err " << r.positionError;
      EXPECT_LT(r.positionError, 1e-6);
      EXPECT_LT(r.orientationError, 1e-5);
      EXPECT_LT((r.q - q).norm(), 1e-4);
    }
  }
}

TEST(PoseIk, ANoisyPoseGivesBestFitJointsAndItsResidual) {
  // A 4-DOF arm cannot match every pose: the position is met, the roll fits the orientation best,
  // and the leftover rotation is reported.
  const auto& arm = test::arm5e();
  const auto ik = model::SlewPlanarIk::fromModel(arm);
  model::JointVector q(4);
  q << -0.2, 0.9, 1.3, 0.4;
  core::Pose bMe = model::tipPose(arm, q);
  const core::Mat3 tilt = Eigen::AngleAxisd(0.05, Vec3::UnitX()).toRotationMatrix();
  bMe.linear() = bMe.linear() * tilt;
  const model::IkResult r = model::solvePoseIk(arm, bMe, q, &*ik);
  EXPECT_TRUE(r.solved());
  EXPECT_LT(r.positionError, 1e-9);
  EXPECT_NEAR(r.orientationError, 0.05, 1e-3);
  EXPECT_NEAR(r.q[3], q[3], 1e-3);
}
