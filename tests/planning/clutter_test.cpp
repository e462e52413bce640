#include "planning/clutter.hpp"

#include <gtest/gtest.h>

#include "planning/benchmark.hpp"
#include "planning/mesh_queries.hpp"
#include "core/error.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

// Whether a point on the panel lies inside any of the blocks.
bool insideAny(const std::vector<planning::ClutterBlock>& blocks, const core::Vec3& p) {
  for (const auto& b : blocks)
    if (planning::insideMesh(planning::blockMesh(b.size, b.name), b.pMx.inverse() * p)) return true;
  return false;
}

}  // namespace

TEST(Clutter, ABlockIsAClosedOutwardBoxOfItsSize) {
  const auto mesh = planning::blockMesh({0.1, 0.2, 0.3}, "test");
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(mesh.volume(), 0.1 * 0.2 * 0.3, 1e-12);  // positive only when every face looks outward
  EXPECT_TRUE(planning::insideMesh(mesh, {0.04, -0.09, 0.14}));
  EXPECT_FALSE(planning::insideMesh(mesh, {0.06, 0.0, 0.0}));
}

TEST(Clutter, ACageLeavesItsWindowOpenAndClosesAroundIt) {
  const core::Pose pMo = core::makePose({0.1, -0.2, 0.1}, {2.9, 0.0, 1.57});
  const double opening = 0.12, depth = 0.1, wall = 0.01;
  const auto blocks = planning::cageBlocks("cage", pMo, opening, depth, 0.3, wall, 0.05);
  ASSERT_EQ(blocks.size(), 8u);
  const double plate = -depth - 0.5 * wall;  // the plate's mid-plane along the approach
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.0, 0.0, plate)));
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.055, 0.055, plate)));  // just inside the window's corner
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.065, 0.0, plate)));     // just outside its side
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.0, -0.1, plate)));
  EXPECT_TRUE(insideAny(blocks, pMo * core::Vec3(0.145, 0.0, 0.0)));       // a side wall, level with the device
  EXPECT_FALSE(insideAny(blocks, pMo * core::Vec3(0.0, 0.0, 0.0)));        // the device itself is clear
  // No two blocks overlap: their volumes add up to the cage's.
  double volume = 0.0;
  for (const auto& b : blocks) volume += b.size.prod();
  const double outer = 0.3, inner = outer - 2.0 * wall, length = 0.05 + depth;
  EXPECT_NEAR(volume, (outer * outer - opening * opening) * wall + (outer * outer - inner * inner) * length, 1e-12);
}

TEST(Clutter, BlocksBecomeObstaclesOfTheCollisionWorld) {
  const auto& base = test::tankModel()->robot();
  // A block over the valve's pre-manipulation waypoint: the approach cannot be posed.
  const core::Vec3 pre = base.pMo(model::Task::Valve) * core::Vec3(0.0, 0.0, -0.07);
  const auto world = planning::withClutter(base, base.panel.wMp, {{"lump", core::makePose(pre, core::Vec3::Zero()), {0.06, 0.06, 0.06}}});
  const auto model = std::make_shared<const planning::CollisionModel>(world);
  EXPECT_GE(model->environmentIndex("lump"), 0);
  const auto posed = planning::worldApproachProblem(model, model::Task::Valve, "pre_manipulation");
  ASSERT_FALSE(posed.problem);
  EXPECT_NE(posed.error->message.find("lump"), std::string::npos) << posed.error->message;
  EXPECT_TRUE(planning::worldApproachProblem(test::tankModel(), model::Task::Valve, "pre_manipulation").problem);
  EXPECT_THROW(planning::withClutter(*world, base.panel.wMp, {{"lump", core::Pose::Identity(), {0.01, 0.01, 0.01}}}), core::InputError);
}

TEST(Clutter, MovingThePanelMovesItsDevicesAndClutter) {
  const auto& base = test::tankModel()->robot();
  const core::Pose wMp = base.panel.wMp * core::makePose({0.02, 0.0, 0.0}, core::Vec3::Zero());
  const auto world = planning::withClutter(base, wMp, {});
  EXPECT_NEAR((world->bMo(model::Task::Valve).translation() - base.bMo(model::Task::Valve).translation()).norm(), 0.02, 1e-12);
}
