#include "planning/clutter.hpp"

#include <gtest/gtest.h>

#include "planning/benchmark.hpp"
#include "core/error.hpp"
#include "planning/support.hpp"

using namespace panelsim;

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
