#include "model/collision_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "model/test_support.hpp"

using namespace panelsim;

namespace {
std::vector<std::string> names(const model::ArmModel& arm, const std::vector<model::LinkPair>& pairs) {
  std::vector<std::string> out;
  for (const auto& p : pairs) out.push_back(arm.links[p.link].name + "–" + arm.links[p.other].name);
  return out;
}
bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }
}  // namespace

TEST(CollisionPairs, SelfCandidatesLeaveOutNeighboursTheJawsAndWhatNeverMoves) {
  const model::ArmModel& arm = test::arm5e();
  const std::vector<std::string> pairs = names(arm, model::selfCollisionCandidates(arm));
  // Neighbours along the chain (part1 hangs from part0 through the geometry-less kinematic_base),
  // and the two jaws.
  for (const char* p : {"part1–part0", "part2–part1", "part3–part2", "part4_base–part3", "part4_jaw1–part4_base", "part4_jaw2–part4_base",
                        "part4_jaw2–part4_jaw1"}) {
    EXPECT_FALSE(has(pairs, p)) << p;
  }
  // Everything else, the later link first: geometry decides the rest (part2–part0 overlap by
  // construction, which each collision world finds on its own).
  for (const char* p : {"part2–part0", "part3–part0", "part3–part1", "part4_base–part2", "part4_jaw1–part3", "part4_jaw2–part1"}) {
    EXPECT_TRUE(has(pairs, p)) << p;
  }
  EXPECT_EQ(pairs.size(), 14u);
}

TEST(CollisionPairs, EveryMovingLinkMayTouchTheVehicleAndTheFixedOneMayNot) {
  const model::ArmModel& arm = test::arm5e();
  std::vector<std::string> links;
  for (int l : model::vehicleCollisionLinks(arm)) links.push_back(arm.links[l].name);
  EXPECT_EQ(links, (std::vector<std::string>{"part1", "part2", "part3", "part4_base", "part4_jaw1", "part4_jaw2"}));
  EXPECT_FALSE(model::linkMoves(arm, arm.linkIndex("part0")));
  EXPECT_TRUE(model::isJaw(arm, arm.linkIndex("part4_jaw2")));  // a mimic of the gripper
  EXPECT_FALSE(model::isJaw(arm, arm.linkIndex("part4_base")));
}

TEST(CollisionPairs, TheSamplesAreSeededAndWithinTheLimits) {
  const model::ArmModel& arm = test::arm5e();
  const auto a = model::allowedCollisionSamples(arm), b = model::allowedCollisionSamples(arm);
  ASSERT_EQ(a.size(), 256u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].q, b[k].q);
    EXPECT_TRUE(arm.withinLimits(a[k].q));
    EXPECT_GE(a[k].jaw, arm.joints[arm.gripperJoint].lower);
    EXPECT_LE(a[k].jaw, arm.joints[arm.gripperJoint].upper);
  }
}
