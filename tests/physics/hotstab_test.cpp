// The hot-stab connector, with the socket as contact geometry and as the capture rule: stays
// seated under gravity and current, comes out at the pull force, seats only past the detent, and
// is unplugged and plugged by the arm with a closed grasp. With contacts, a probe that arrives too
// far off the axis or tilted stops on the socket (wedged or on the face), one within the mouth
// slides in.
#include "physics/hotstab.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> tank(const std::string& socket = "contact") {
  return test::loadWorld("tank.yaml", {{"physics.socket", socket}});
}

class Socket : public ::testing::TestWithParam<const char*> {};

// The socket axis (into the socket) in the world.
core::Vec3 axis(const model::World& world) { return (world.spec.panel.wMp * world.spec.panel.hotstab.pMo).linear().col(2); }

// Holds `force` along the axis (positive inward) until the connector's position stops changing.
void pushFor(physics::PhysicsWorld& physics, double force, double seconds) {
  physics.setConnectorForce(force * axis(physics.world()));
  test::run(physics, seconds);
}

}  // namespace

TEST_P(Socket, StaysSeatedUnderGravityAndAStrongCurrent) {
  const auto world = test::loadWorld("tank.yaml", {{"physics.socket", GetParam()},
                                                   {"vehicle.mode", "docked"},
                                                   {"current.model", "constant"},
                                                   {"current.speed", "1.5"},
                                                   {"current.heading", "3.1"}});  // toward the vehicle: pulls it out
  physics::PhysicsWorld physics(world, 1);
  physics.setCommands(test::hold(*world));
  test::run(physics, 10.0);
  EXPECT_TRUE(physics.state().connectorSeated);
  EXPECT_NEAR(physics.state().connectorDepth, world->spec.panel.hotstab.insertionLength, 1e-3);
}

TEST_P(Socket, ComesOutOnlyWhenPulledHarderThanDetentAndFriction) {
  const auto world = tank(GetParam());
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

TEST_P(Socket, TheInsertionForceIsWhatTheSeatedSocketResists) {
  // Still water and a horizontal axis: the connector's net weight has no axial part. Pushed into
  // the seat's stop the socket pushes back as hard; pulled below detent + friction it holds the
  // connector in with as much (a negative insertion force).
  const auto world = test::loadWorld("tank.yaml", {{"physics.socket", GetParam()}, {"current.model", "constant"}, {"current.speed", "0"}});
  ASSERT_NEAR(axis(*world).z(), 0.0, 1e-9);
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  physics::PhysicsWorld physics(world, 1);
  pushFor(physics, 30.0, 1.0);
  EXPECT_NEAR(physics.state().insertionForce, 30.0, 0.5);
  const double pull = 0.5 * (h.detentForce + h.insertionFriction);
  pushFor(physics, -pull, 1.0);
  EXPECT_TRUE(physics.state().connectorSeated);
  EXPECT_NEAR(physics.state().insertionForce, -pull, 0.5);
}

TEST_P(Socket, SeatsOnlyWhenPushedPastTheDetent) {
  const auto world = tank(GetParam());
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  physics::PhysicsWorld physics(world, 1);
  // Pulled half-way out of the detent and let go, it stays; a push below detent + friction does
  // not move it...
  physics.setConnectorForce(-40.0 * axis(*world));
  while (physics.state().connectorDepth > h.insertionLength - 0.5 * h.detentTravel) physics.step();
  pushFor(physics, 0.0, 0.5);
  const double atDetent = physics.state().connectorDepth;
  EXPECT_LT(atDetent, h.insertionLength - 0.002);
  EXPECT_GT(atDetent, h.insertionLength - h.detentTravel);
  EXPECT_FALSE(physics.state().connectorSeated);
  pushFor(physics, 0.9 * (h.detentForce + h.insertionFriction), 2.0);
  EXPECT_FALSE(physics.state().connectorSeated);
  EXPECT_NEAR(physics.state().connectorDepth, atDetent, 1e-5);
  // ...and one above it seats the connector.
  pushFor(physics, 1.2 * (h.detentForce + h.insertionFriction), 1.0);
  EXPECT_TRUE(physics.state().connectorSeated);
}

TEST(CaptureSocket, OutOfTheDetentFrictionHoldsItAndAGentlePushStopsAtTheDetent) {
  const auto world = tank("capture");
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
  // Pushed gently in, it stops where the detent begins.
  physics.setConnectorForce(1.25 * h.insertionFriction * axis(*world));
  while (physics.state().connectorDepth < h.insertionLength - h.detentTravel && physics.state().time < 20.0) physics.step();
  test::run(physics, 0.5);
  const double atDetent = physics.state().connectorDepth;
  EXPECT_GT(atDetent, h.insertionLength - h.detentTravel);
  EXPECT_LT(atDetent, h.insertionLength - h.detentTravel / 2);  // its momentum carries it a little in
  EXPECT_FALSE(physics.state().connectorSeated);
}

TEST(ContactSocket, LetGoInTheBoreItsWeightTiltsItAndTheBoreWedgesIt) {
  // Pulled out of the latch and let go, the probe is held only by the seal's friction and the
  // bore's contacts: its weight tilts it within the bore's play until two-point contact wedges it
  // (the classic jam of a peg in a hole), and a push below the detent's force barely moves it.
  const auto world = tank();
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  physics::PhysicsWorld physics(world, 1);
  physics.setConnectorForce(-40.0 * axis(*world));
  while (physics.state().connectorDepth > h.insertionLength - 1.5 * h.detentTravel) physics.step();
  pushFor(physics, 0.0, 1.0);
  const double rest = physics.state().connectorDepth;
  EXPECT_GT(rest, 0.02);
  EXPECT_LT(rest, h.insertionLength - h.detentTravel);
  const double tilt = std::acos(std::clamp(physics.state().wMh.linear().col(2).dot(axis(*world)), -1.0, 1.0));
  EXPECT_GT(tilt, 1.0 * M_PI / 180.0);
  pushFor(physics, 20.0, 2.0);
  EXPECT_LT(physics.state().connectorDepth - rest, 0.003);
}

TEST_P(Socket, TheArmUnplugsAndPlugsItWithAClosedGrasp) {
  const auto world = tank(GetParam());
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

INSTANTIATE_TEST_SUITE_P(HotStab, Socket, ::testing::Values("contact", "capture"));

namespace {

// A connector let go at sMh (in the socket frame: z into it) and pushed along the socket axis with
// `force` for `seconds` by a hand that holds it square (its rotation locked; a free probe pushed at
// its centre pivots on whatever it touches first and swings off the housing), the socket
// (physics.socket: contact) and the connector alone in a bare world, which has no panel behind the
// housing. Returns the probe's depth past the face at the end.
struct Push {
  double depth = 0.0;
  bool engaged = false;
  double insertionForce = 0.0;  // N, the socket's push back at the last step
};
Push pushFreeConnector(const std::vector<model::Override>& overrides, const core::Pose& sMh, double force, double seconds) {
  std::vector<model::Override> contact{{"physics.socket", "contact"}};
  contact.insert(contact.end(), overrides.begin(), overrides.end());
  const auto world = test::loadWorld("tank.yaml", contact);
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  test::BareWorld bare;
  physics::ShapeStore shapes;
  physics::HotStab hotstab(h, world->spec.panel.wMp, world->connectorMesh, world->socketMesh, world->spec.physics,
                           world->spec.current.waterDensity, bare.dynamics, shapes);
  const physics::Flow still{core::Vec3::Zero(), core::Vec3::Zero(), world->spec.current.waterDensity};
  const core::Vec3 axis = hotstab.wMs().linear().col(2);
  // Out of its socket, then where the test wants it, at rest.
  while (hotstab.inSocket()) {
    hotstab.beforeStep(still, -60.0 * axis);
    bare.dynamics.stepSimulation(1e-3, 0, 1e-3);
    hotstab.afterStep(1e-3);
  }
  btRigidBody& body = hotstab.device().body();
  body.setCenterOfMassTransform(physics::toBt(core::Pose(hotstab.wMs() * sMh * hotstab.device().cMo().inverse())));
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.setAngularFactor(0.0);
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    hotstab.beforeStep(still, force * axis);
    bare.dynamics.stepSimulation(1e-3, 0, 1e-3);
    hotstab.afterStep(1e-3);
  }
  return {hotstab.depth(), hotstab.engaged(), hotstab.insertionForce()};
}

core::Pose offAxis(double lateral, double beforeFace, const model::World& w) {
  return core::makePose({lateral, 0.0, -w.spec.panel.hotstab.insertionLength - beforeFace}, {0, 0, 0});
}

}  // namespace

TEST(ContactSocket, AProbeLandingOnTheBellMouthSlidesInToTheLatch) {
  // 15 mm off the axis, 2 cm before the face: its rim lands on the 30° cone, which steers it in;
  // 6 N is more than the seal's friction and less than the detent's: it stops in the latch. (A
  // 20 N push arrives at the latch fast enough to run through the detent's centimetre and seat.)
  const auto world = tank();
  const model::HotStabSpec& h = world->spec.panel.hotstab;
  const Push p = pushFreeConnector({{"physics.gravity", "0"}}, offAxis(0.015, 0.02, *world), 6.0, 3.0);
  EXPECT_TRUE(p.engaged);
  EXPECT_GT(p.depth, h.insertionLength - h.detentTravel - 0.003);  // on the latch, in its detent...
  EXPECT_LT(p.depth, h.insertionLength - 0.002);                   // ...and not seated
}

TEST(ContactSocket, AProbeOutsideTheMouthStopsOnTheFace) {
  // 30 mm off the axis its rim is beyond the Ø 80 mm mouth: it pushes on the housing's face.
  const Push p = pushFreeConnector({{"physics.gravity", "0"}}, offAxis(0.03, 0.02, *tank()), 20.0, 3.0);
  EXPECT_FALSE(p.engaged);
  EXPECT_EQ(p.depth, 0.0);
}

TEST(ContactSocket, FrictionBeyondTheConesAngleWedgesTheProbeOnIt) {
  // The same landing as the one that slides in, with a friction coefficient above cot(30°) = 1.73:
  // the cone's wall can no longer turn the push into sliding, and the probe sticks in the mouth.
  const auto world = tank();
  const Push p = pushFreeConnector({{"physics.gravity", "0"}, {"physics.contact_friction", "3"}}, offAxis(0.015, 0.02, *world), 20.0, 3.0);
  EXPECT_FALSE(p.engaged);
  EXPECT_LT(p.depth, 0.02);  // on the cone, short of the bore
}

TEST(ContactSocket, WhereverThePushedProbeStopsTheSocketTakesThePush) {
  // At rest under a 20 N push (no gravity, still water), the socket pushes back 20 N along its
  // axis: through the joint's stop when it slid in and seated, through the face's or the cone's
  // contacts (normal and friction) when it stopped outside or wedged (there within 1 N: the
  // wedged probe still creeps as the solver's friction rows settle).
  const auto world = tank();
  const std::vector<model::Override> noGravity{{"physics.gravity", "0"}};
  const Push latched = pushFreeConnector(noGravity, offAxis(0.015, 0.02, *world), 20.0, 3.0);
  const Push onFace = pushFreeConnector(noGravity, offAxis(0.03, 0.02, *world), 20.0, 3.0);
  const Push wedged = pushFreeConnector({{"physics.gravity", "0"}, {"physics.contact_friction", "3"}}, offAxis(0.015, 0.02, *world), 20.0, 3.0);
  ASSERT_TRUE(latched.engaged);
  ASSERT_FALSE(onFace.engaged);
  ASSERT_FALSE(wedged.engaged);
  EXPECT_NEAR(latched.insertionForce, 20.0, 0.5);
  EXPECT_NEAR(onFace.insertionForce, 20.0, 1.0);
  EXPECT_NEAR(wedged.insertionForce, 20.0, 1.0);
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
