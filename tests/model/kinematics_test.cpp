#include "model/kinematics.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "model/test_support.hpp"

using namespace panelsim;
using core::Pose;
using core::Vec3;

namespace {

// The standard DH table of UJI's ARM5E driver (../shared/FACTS.md): joint i is
// Rz(q + offset) · Tz(d) · Tx(a) · Rx(alpha).
Pose dhTool(const model::JointVector& q) {
  struct Row {
    double a, alpha, d, offset;
  };
  const Row rows[4] = {{0.08052, M_PI / 2, 0.0, 0.0},
                       {0.44278, 0.0, 0.0, 7.98 * M_PI / 180},
                       {-0.083, M_PI / 2, 0.0, 113.0 * M_PI / 180},
                       {0.0, 0.0, 0.49938, 0.0}};
  Pose M = Pose::Identity();
  for (int i = 0; i < 4; ++i) {
    M = M * Eigen::AngleAxisd(q[i] + rows[i].offset, Vec3::UnitZ()) * Eigen::Translation3d(rows[i].a, 0, rows[i].d) *
        Eigen::AngleAxisd(rows[i].alpha, Vec3::UnitX());
  }
  return M;
}

}  // namespace

TEST(Kinematics, AgreesWithTheDhTable) {
  const auto& arm = test::arm5e();
  core::RandomStream rng(2024, "dh");
  // The URDF's end_effector lies a constant 6.844 mm short of the DH tool point along the tool z
  // (FACTS.md); the DH numbers carry 5-6 digits, so positions agree to about 1e-6 m.
  double worstPosition = 0, worstAngle = 0, toolOffset = 0;
  for (int i = 0; i < 1000; ++i) {
    const model::JointVector q = test::randomJoints(arm, rng);
    const Pose urdf = model::tipPose(arm, q);
    const Pose dh = dhTool(q);
    const Vec3 dhInUrdfTool = urdf.inverse() * dh.translation();
    toolOffset = dhInUrdfTool.z();
    worstPosition = std::max(worstPosition, (dhInUrdfTool - Vec3(0, 0, 0.006844)).norm());
    worstAngle = std::max(worstAngle, core::rotationAngleBetween(urdf.linear(), dh.linear()));
  }
  EXPECT_LT(worstPosition, 1e-6);
  EXPECT_LT(worstAngle, 1e-9);
  EXPECT_NEAR(toolOffset, 0.006844, 1e-6);
}

TEST(Kinematics, MatchesTheUwsimUrdf) {
  const auto uwsim = test::sourceDir() / ".." / "shared" / "external" / "uwsim" / "g500ARM5.urdf";
  if (!std::filesystem::exists(uwsim)) GTEST_SKIP() << "no " << uwsim;
  // Its .osg meshes are not public: loading for kinematics must tolerate them, with warnings.
  const model::ArmModel theirs = model::loadArmModel(uwsim, "kinematic_base", "end_effector", model::MeshPolicy::Warn);
  EXPECT_FALSE(theirs.warnings.empty());
  ASSERT_EQ(theirs.dof(), 4);
  const auto& ours = test::arm5e();
  core::RandomStream rng(7, "uwsim");
  for (int i = 0; i < 500; ++i) {
    const model::JointVector q = test::randomJoints(ours, rng);
    const Pose a = model::tipPose(ours, q), b = model::tipPose(theirs, q);
    // UWSim writes π/2 as 1.570796327 (3e-10 off): agreement is to a few 1e-10.
    ASSERT_LT((a.translation() - b.translation()).norm(), 2e-9);
    ASSERT_LT(core::rotationAngleBetween(a.linear(), b.linear()), 2e-9);
  }
  // The jaws too: the same joint names, so the same poses.
  const int j1 = ours.linkIndex("part4_jaw1"), t1 = theirs.linkIndex("part4_jaw1");
  const model::JointVector q = test::randomJoints(ours, rng);
  EXPECT_LT((model::linkPose(ours, q, 0.3, j1).translation() - model::linkPose(theirs, q, 0.3, t1).translation()).norm(), 2e-9);
}

TEST(Kinematics, JacobianEqualsFiniteDifferences) {
  const auto& arm = test::arm5e();
  core::RandomStream rng(3, "jacobian");
  for (int trial = 0; trial < 100; ++trial) {
    const model::JointVector q = test::randomJoints(arm, rng);
    const model::Jacobian J = model::tipJacobian(arm, q);
    const Pose M = model::tipPose(arm, q);
    for (int k = 0; k < arm.dof(); ++k) {
      const double h = 1e-6;
      model::JointVector qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Pose Mp = model::tipPose(arm, qp), Mm = model::tipPose(arm, qm);
      const Vec3 v = (Mp.translation() - Mm.translation()) / (2 * h);
      const Vec3 w = core::rotationLog(Mm.linear().transpose() * Mp.linear()) / (2 * h);
      EXPECT_LT((J.col(k).head<3>() - v).norm(), 1e-7);
      EXPECT_LT((J.col(k).tail<3>() - M.linear() * w).norm(), 1e-7);
    }
  }
}

TEST(Kinematics, AllLinkPosesAgreeWithTheChain) {
  const auto& arm = test::arm5e();
  core::RandomStream rng(4, "links");
  std::vector<Pose> poses;
  for (int i = 0; i < 50; ++i) {
    const model::JointVector q = test::randomJoints(arm, rng);
    model::linkPoses(arm, q, 0.2, poses);
    EXPECT_LT((poses[arm.tipLink].matrix() - model::tipPose(arm, q).matrix()).norm(), 1e-12);
    EXPECT_LT((poses[arm.baseLink].matrix() - Pose::Identity().matrix()).norm(), 1e-12);
  }
}

TEST(Kinematics, JawsMoveSymmetrically) {
  // The mimic jaw follows JawOpening: both jaws mirror each other about the palm's y-z plane.
  const auto& arm = test::arm5e();
  model::JointVector q(4);
  q << 0.1, 0.8, 1.2, 0.0;
  const int wrist = arm.linkIndex("part4_base"), j1 = arm.linkIndex("part4_jaw1"), j2 = arm.linkIndex("part4_jaw2");
  for (double alpha : {0.0, 0.3, 0.7}) {
    std::vector<Pose> p;
    model::linkPoses(arm, q, alpha, p);
    const Vec3 tip1 = p[wrist].inverse() * (p[j1] * Vec3(0, 0, 0.1));
    const Vec3 tip2 = p[wrist].inverse() * (p[j2] * Vec3(0, 0, 0.1));
    EXPECT_NEAR(tip1.x(), -tip2.x(), 1e-12);
    EXPECT_NEAR(tip1.z(), tip2.z(), 1e-12);
    EXPECT_NEAR(tip2.x() - 0.04, 0.1 * std::sin(alpha), 1e-12);  // opening swings the tips apart
  }
}
