#include "planning/collision_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning/motion.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {
bool checked(const planning::CollisionModel& m, const std::string& pair) {
  const auto& pairs = m.checkedPairs();
  return std::any_of(pairs.begin(), pairs.end(), [&](const planning::BodyPair& p) { return m.pairName(p) == pair; });
}
}  // namespace

TEST(CollisionModel, HasTheArmLinksAndTheEnvironment) {
  const auto& m = *test::tankModel();
  std::vector<std::string> arm;
  for (const auto& b : m.armBodies()) arm.push_back(b.name);
  EXPECT_EQ(arm, (std::vector<std::string>{"part0", "part1", "part2", "part3", "part4_base", "part4_jaw1", "part4_jaw2"}));
  for (const char* name : {"panel", "valve", "hotstab_connector", "hotstab_socket", "vehicle"}) EXPECT_GE(m.environmentIndex(name), 0) << name;
}

TEST(CollisionModel, AllowedCollisionMatrix) {
  const auto& m = *test::tankModel();
  // Neighbours along the chain (part0 and part1 through the geometry-less kinematic_base), the
  // jaws with each other, and part0 inside the hull it is mounted in are never checked.
  for (const char* pair : {"part1–part0", "part2–part1", "part3–part2", "part4_base–part3", "part4_jaw1–part4_base",
                           "part4_jaw2–part4_base", "part4_jaw2–part4_jaw1", "part0–vehicle"}) {
    EXPECT_FALSE(checked(m, pair)) << pair;
  }
  // part0's casing and part2's shoulder hub overlap at every configuration: found by sampling.
  EXPECT_EQ(m.alwaysTouching(), std::vector<std::string>{"part2–part0"});
  for (const char* pair : {"part4_jaw1–part3", "part4_base–part2", "part3–part1", "part1–vehicle", "part2–vehicle", "part4_jaw2–panel",
                           "part3–hotstab_socket", "part0–panel"}) {
    EXPECT_TRUE(checked(m, pair)) << pair;
  }
}

TEST(CollisionModel, ReachBoundsHowFarEveryVertexMoves) {
  // Two ways: the bound of motion.hpp against the largest vertex displacement actually seen along
  // small joint-space steps from random configurations. The bound must hold and not be absurd.
  const auto& m = *test::tankModel();
  const model::ArmModel& arm = m.arm();
  core::RandomStream rng(11, "reach");
  double worstRatio = 0.0;
  for (int k = 0; k < 300; ++k) {
    const planning::ArmState a{test::randomJoints(arm, rng), rng.uniform(0.0, 1.0)};
    planning::ArmState b = a;
    for (int i = 0; i < arm.dof(); ++i) b.q[i] += rng.uniform(-0.02, 0.02);
    b.jaw += rng.uniform(-0.02, 0.02);
    std::array<core::Pose, planning::kMaxLinks> Pa, Pb;
    m.kinematics().compute(a.q, a.jaw, Pa.data());
    m.kinematics().compute(b.q, b.jaw, Pb.data());
    for (const auto& body : m.armBodies()) {
      double moved = 0.0;
      for (const auto& v : body.shape.mesh.vertices) moved = std::max(moved, (Pa[body.link] * v - Pb[body.link] * v).norm());
      const double bound = planning::bodyDisplacement(body, a, b);
      EXPECT_LE(moved, bound * (1.0 + 1e-3) + 1e-12) << body.name;
      if (bound > 0) worstRatio = std::max(worstRatio, moved / bound);
    }
  }
  EXPECT_GT(worstRatio, 0.3) << "the bound is far looser than the motion";
}
