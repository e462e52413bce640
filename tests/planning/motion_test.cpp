#include "planning/motion.hpp"

#include <gtest/gtest.h>

#include "planning/problem.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

const core::Pose& valveFrame() {
  static const core::Pose bMo = test::tankModel()->robot().bMo(model::Task::Valve);
  return bMo;
}

// The IK solution with the tool at point p of the valve's object frame (the task's roll), on the
// branch of the valve's pre-manipulation posture (slew 0.25, elbow up).
model::JointVector toolAt(const planning::Scene& scene, const core::Vec3& p) {
  const core::Pose bMt = valveFrame() * Eigen::Translation3d(p.x(), p.y(), 0.0);
  const model::JointVector pre = (model::JointVector(4) << 0.25, 1.2, 1.39, 1.57).finished();
  model::JointVector best;
  for (const auto& q : planning::waypointSolutions(scene.model().robot(), bMt, p.z()))
    if (best.size() == 0 || (q - pre).norm() < (best - pre).norm()) best = q;
  return best;
}

// A sideways sweep of the closed gripper across the front of the valve's T-bar (Ø 14 mm): both
// ends clear of the bar, the middle in it by a few millimetres. The depth is set by bisection on
// how deep the ends are, because a joint-space line bows the tool path (by 2 cm here).
struct Clip {
  planning::ArmState a, b;
  double middleDepth = 0.0;
};

Clip tBarClip(const planning::Scene& scene) {
  double lo = -0.03, hi = 0.03;
  Clip clip;
  for (int it = 0; it < 40; ++it) {
    const double z = 0.5 * (lo + hi);
    clip.a = {toolAt(scene, {-0.11, 0.0, z}), 0.0};
    clip.b = {toolAt(scene, {0.10, 0.0, z}), 0.0};
    const planning::ArmState mid = planning::interpolate(clip.a, clip.b, 0.5);
    const auto c = scene.deepestContact(mid.q, 0.0);
    clip.middleDepth = c ? c->depth : 0.0;
    if (clip.middleDepth > 0.002) hi = z;
    else lo = z;
  }
  return clip;
}

}  // namespace

TEST(Motion, StepsKeepEveryPointWithinTheResolution) {
  const auto& m = *test::tankModel();
  const planning::ArmState a{(model::JointVector(4) << 0.0, 1.0, 1.4, 0.0).finished(), 0.0};
  const planning::ArmState b{(model::JointVector(4) << 0.3, 1.2, 1.0, 1.0).finished(), 0.0};
  const double D = planning::maxDisplacement(m, a, b);
  EXPECT_NEAR(D, 0.3 * m.axisReach(0) + 0.2 * m.axisReach(1) + 0.4 * m.axisReach(2) + 1.0 * m.axisReach(3), 0.3);
  const int n = planning::stepsFor(m, a, b, 0.005);
  EXPECT_LE(D / n, 0.005);
  EXPECT_GT(D / (n - 1), 0.005);
}

TEST(Motion, KnownFreeAndCollidingSegments) {
  const planning::Scene scene = test::tankScene();
  const auto& w = scene.model().robot();
  const planning::ArmState rest{w.initialArmPosture(model::Task::Valve), 0.0};
  const planning::ArmState pre{toolAt(scene, {0.0, 0.0, -0.07}), 0.0};
  ASSERT_EQ(pre.q.size(), 4);
  EXPECT_FALSE(planning::firstContactDiscrete(scene, rest, pre).has_value());
  EXPECT_FALSE(planning::firstContactContinuous(scene, rest, pre).has_value());
  // Straight on into the valve: blocked by its handle.
  const planning::ArmState through{toolAt(scene, {0.0, 0.0, 0.05}), 0.0};
  const auto hit = planning::firstContactDiscrete(scene, pre, through);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NE(hit->contact.pairName.find("valve"), std::string::npos) << hit->contact.pairName;
  const auto touch = planning::firstContactContinuous(scene, pre, through);
  ASSERT_TRUE(touch.has_value());
  // The continuous check finds the first touch, at or before the first sample in contact.
  EXPECT_LE(touch->fraction, hit->fraction);
  EXPECT_GT(touch->fraction, hit->fraction - 1.5 / planning::stepsFor(scene.model(), pre, through, planning::kDefaultResolution));
}

TEST(Motion, AClipBetweenTwoSamplesIsCaught) {
  const planning::Scene scene = test::tankScene();
  const Clip clip = tBarClip(scene);
  ASSERT_EQ(clip.a.q.size(), 4);
  ASSERT_EQ(clip.b.q.size(), 4);
  ASSERT_TRUE(scene.isFree(clip.a.q, 0.0));
  ASSERT_TRUE(scene.isFree(clip.b.q, 0.0));
  ASSERT_GT(clip.middleDepth, 0.0005);
  ASSERT_LT(clip.middleDepth, 0.008);
  // Sampled only at its ends the motion looks free; at the stated resolution it is not, and the
  // continuous check needs no resolution at all.
  EXPECT_FALSE(planning::firstContactDiscrete(scene, clip.a, clip.b, 10.0).has_value());
  const auto discrete = planning::firstContactDiscrete(scene, clip.a, clip.b);
  ASSERT_TRUE(discrete.has_value());
  EXPECT_NE(discrete->contact.pairName.find("valve"), std::string::npos) << discrete->contact.pairName;
  const auto continuous = planning::firstContactContinuous(scene, clip.a, clip.b);
  ASSERT_TRUE(continuous.has_value());
  EXPECT_NE(continuous->contact.pairName.find("valve"), std::string::npos);
  EXPECT_GT(continuous->fraction, 0.05);  // where the jaws reach the end of the bar
  EXPECT_LT(continuous->fraction, 0.5);
  // verifyPath reports it on the segment, found by the discrete pass.
  const auto v = planning::verifyPath(scene, {clip.a, clip.b});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->segment, 0);
  std::printf("clip: a = %.6f %.6f %.6f %.6f, b = %.6f %.6f %.6f %.6f, depth %.4f\n", clip.a.q[0], clip.a.q[1], clip.a.q[2], clip.a.q[3],
              clip.b.q[0], clip.b.q[1], clip.b.q[2], clip.b.q[3], clip.middleDepth);
}

TEST(Motion, TheContinuousCheckCatchesAContactThinnerThanTheResolution) {
  // With the resolution coarser than the clip, only the continuous pass of verifyPath finds it.
  const planning::Scene scene = test::tankScene();
  const Clip clip = tBarClip(scene);
  const auto v = planning::verifyPath(scene, {clip.a, clip.b}, 10.0);
  ASSERT_TRUE(v.has_value());
  EXPECT_TRUE(v->foundContinuously);
}
