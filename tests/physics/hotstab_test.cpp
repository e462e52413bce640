// The hot-stab connector: stays seated under gravity and current, comes out at the pull force,
// seats only past the detent, and is unplugged and plugged by the arm with a closed grasp.
#include "physics/hotstab.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/test_support.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> tank() {
  static const auto world = test::loadWorld("tank.yaml");
  return world;
}

// The socket axis (into the socket) in the world.
core::Vec3 axis(const model::World& world) { return (world.spec.panel.wMp * world.spec.panel.hotstab.pMo).linear().col(2); }

// Holds `force` along the axis (positive inward) until the connector's position stops changing.
void pushFor(physics::PhysicsWorld& physics, double force, double seconds) {
  physics.setConnectorForce(force * axis(physics.world()));
  test::run(physics, seconds);
}

}  // namespace

TEST(HotStab, StaysSeatedUnderGravityAndAStrongCurrent) {
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.mode", "docked"},
                                                   {"current.model", "constant"},
                                                   {"current.speed", "1.5"},
                                                   {"current.heading", "3.1"}});  // toward the vehicle: pulls it out
  physics::PhysicsWorld physics(world, 1);
  physics.setCommands(test::hold(*world));
  test::run(physics, 10.0);
  EXPECT_TRUE(physics.state().connectorSeated);
  EXPECT_NEAR(physics.state().connectorDepth, world->spec.panel.hotstab.insertionLength, 1e-3);
}

TEST(HotStab, ComesOutOnlyWhenPulledHarderThanDetentAndFriction) {
  const auto world = tank();
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  const double hold = h.detentForce + h.insertionFriction;
  physics::PhysicsWorld physics(world, 1);
  pushFor(physics, -0.9 * hold, 2.0);
  EXPECT_TRUE(physics.state().connectorSeated);
  EXPECT_GT(physics.state().connectorDepth, h.insertionLength - 1e-4);
  pushFor(physics, -1.1 * hold, 1.0);
  EXPECT_FALSE(physics.state().connectorSeated);
  EXPECT_LT(physics.state().connectorDepth, h.insertionLength - h.detentTravel);
  // Out of the detent, the insertion friction alone resists: it keeps sliding and leaves the socket.
  pushFor(physics, -1.5 * h.insertionFriction, 5.0);
  EXPECT_EQ(physics.state().connectorDepth, 0.0);
  EXPECT_TRUE(physics.state().fault.empty()) << physics.state().fault;
}

TEST(HotStab, SeatsOnlyWhenPushedPastTheDetent) {
  const auto world = tank();
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  physics::PhysicsWorld physics(world, 1);
  // Pull it out of the detent, then let go: friction stops it inside the socket and holds it.
  physics.setConnectorForce(-40.0 * axis(*world));
  while (physics.state().connectorDepth > h.insertionLength - 1.5 * h.detentTravel) physics.step();
  pushFor(physics, 0.0, 1.0);
  const double rest = physics.state().connectorDepth;
  EXPECT_GT(rest, 0.02);
  EXPECT_LT(rest, h.insertionLength - h.detentTravel);
  pushFor(physics, 0.0, 1.0);
  EXPECT_NEAR(physics.state().connectorDepth, rest, 1e-5);
  // Pushed gently in, it stops where the detent begins; a push above the friction but below
  // detent + friction does not move it past...
  physics.setConnectorForce(1.25 * h.insertionFriction * axis(*world));
  while (physics.state().connectorDepth < h.insertionLength - h.detentTravel && physics.state().time < 20.0) physics.step();
  test::run(physics, 0.5);
  const double atDetent = physics.state().connectorDepth;
  EXPECT_GT(atDetent, h.insertionLength - h.detentTravel);
  EXPECT_LT(atDetent, h.insertionLength - h.detentTravel / 2);  // its momentum carries it a little in
  pushFor(physics, 0.9 * (h.detentForce + h.insertionFriction), 2.0);
  EXPECT_FALSE(physics.state().connectorSeated);
  EXPECT_NEAR(physics.state().connectorDepth, atDetent, 1e-5);
  // ...and one above it seats the connector.
  pushFor(physics, 1.2 * (h.detentForce + h.insertionFriction), 1.0);
  EXPECT_TRUE(physics.state().connectorSeated);
}

TEST(HotStab, TheArmUnplugsAndPlugsItWithAClosedGrasp) {
  const auto world = tank();
  const model::ControllerSpec& controller = world->spec.controller;
  const model::TaskSpec& task = world->task(model::Task::HotStab);
  physics::PhysicsWorld physics(world, 1);
  physics.placeArm(test::postureAt(*world, model::Task::HotStab, task.waypointOffset("pre_manipulation")),
                   controller.hotstabGripper * world->spec.arm.jawOpenAngle);
  EXPECT_LT(test::driveTo(physics, model::Task::HotStab, task.waypointOffset("manipulation"), controller.hotstabGripper, 4.0), 0.01);
  EXPECT_EQ(physics.state().grasp, model::GraspTarget::None);

  // Close fully: the jaws stop on the handle and hold it.
  physics.setCommands(test::hold(*world, 0.0));
  test::run(physics, 1.5);
  ASSERT_EQ(physics.state().grasp, model::GraspTarget::HotStab);
  EXPECT_GT(physics.state().jaw, 0.1);  // stopped on the 30 mm handle, not closed

  // Unplug: the arm pulls it along the axis, past the detent, out of the socket.
  test::driveTo(physics, model::Task::HotStab, task.waypointOffset("unplug"), 0.0, 8.0);
  EXPECT_EQ(physics.state().connectorDepth, 0.0);
  EXPECT_EQ(physics.state().grasp, model::GraspTarget::HotStab);
  const core::Pose eMh = physics.state().wMl[world->arm.tipLink].inverse() * physics.state().wMh;
  test::run(physics, 2.0);  // held against its weight
  const core::Pose eMhLater = physics.state().wMl[world->arm.tipLink].inverse() * physics.state().wMh;
  EXPECT_LT((eMh.translation() - eMhLater.translation()).norm(), 1e-3);
  // Nor does it turn in the jaws (an explicit grip spring against the connector's small roll
  // inertia spun it there), so it stays within the socket's capture cone for the way back in.
  EXPECT_LT(core::rotationAngleBetween(eMh.linear(), eMhLater.linear()), 1.0 * M_PI / 180.0);
  const core::Mat3 wRs = (world->spec.panel.wMp * world->spec.panel.hotstab.pMo).linear();
  const double tilt = std::acos(std::clamp(physics.state().wMh.linear().col(2).dot(wRs.col(2)), -1.0, 1.0));
  EXPECT_LT(tilt, world->spec.physics.captureAngle);

  // Plug: back in and a centimetre further, pushing it home past the detent.
  test::driveTo(physics, model::Task::HotStab, task.waypointOffset("plug"), 0.0, 8.0);
  EXPECT_TRUE(physics.state().connectorSeated);

  // Open: released, and it stays in.
  physics.setCommands(test::hold(*world, 1.0));
  test::run(physics, 1.0);
  EXPECT_EQ(physics.state().grasp, model::GraspTarget::None);
  EXPECT_TRUE(physics.state().connectorSeated);
  EXPECT_TRUE(physics.state().fault.empty()) << physics.state().fault;
}

TEST(Grasp, JawsClosingOnNothingCloseFully) {
  const auto world = tank();
  physics::PhysicsWorld physics(world, 1);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.4);
  physics.setCommands(test::hold(*world, 0.0));
  test::run(physics, 1.5);
  EXPECT_NEAR(physics.state().jaw, 0.0, 2e-3);
  EXPECT_EQ(physics.state().grasp, model::GraspTarget::None);
}
