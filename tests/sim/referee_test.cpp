#include "sim/referee.hpp"

#include <gtest/gtest.h>

#include "model/kinematics.hpp"

using namespace panelsim;

namespace {
std::shared_ptr<const model::World> tank() {
  static const auto w = model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR);
  return w;
}
// A truth at rest with the arm at q, made from the world's own kinematics.
model::TrueState restState(const model::World& w, const model::JointVector& q) {
  model::TrueState s;
  s.q = q;
  s.wMp = w.spec.panel.wMp;
  std::vector<core::Pose> bMl;
  model::linkPoses(w.arm, q, 0.0, bMl);
  for (const auto& M : bMl) s.wMl.push_back(w.wMb() * M);
  s.connectorDepth = w.spec.panel.hotstab.insertionLength;
  return s;
}
}  // namespace

TEST(Referee, TheValveMustOpenAndCloseAgain) {
  const auto w = tank();
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::Valve));
  r.beginTask(model::Task::Valve);
  s.valveAngle = 0.8;
  r.observe(s);
  s.valveAngle = 0.0;
  EXPECT_FALSE(r.endTask(model::Task::Valve, s).success);
  r.beginTask(model::Task::Valve);
  s.valveAngle = w->spec.panel.valve.range - 0.05;
  r.observe(s);
  s.valveAngle = 0.5;
  const sim::Verdict open = r.endTask(model::Task::Valve, s);
  EXPECT_FALSE(open.success);
  EXPECT_NE(open.reason.find("left open"), std::string::npos);
  r.beginTask(model::Task::Valve);
  s.valveAngle = w->spec.panel.valve.range;
  r.observe(s);
  s.valveAngle = 0.02;
  EXPECT_TRUE(r.endTask(model::Task::Valve, s).success);
}

TEST(Referee, TheConnectorMustComeOutAndBeSeated) {
  const auto w = tank();
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::HotStab));
  r.beginTask(model::Task::HotStab);
  EXPECT_FALSE(r.endTask(model::Task::HotStab, s).success);
  r.beginTask(model::Task::HotStab);
  s.connectorDepth = -0.05;
  s.connectorSeated = false;
  r.observe(s);
  EXPECT_FALSE(r.endTask(model::Task::HotStab, s).success);
  s.connectorDepth = w->spec.panel.hotstab.insertionLength;
  s.connectorSeated = true;
  EXPECT_TRUE(r.endTask(model::Task::HotStab, s).success);
}

TEST(Referee, TheHotStabsVerdictCarriesItsPeakInsertionForce) {
  const auto w = tank();
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::HotStab));
  r.beginTask(model::Task::Valve);  // the valve's task does not count the socket's loads
  s.insertionForce = 50.0;
  r.observe(s);
  EXPECT_EQ(r.endTask(model::Task::Valve, s).peakInsertionForce, 0.0);
  r.beginTask(model::Task::HotStab);
  for (const double f : {-30.0, 12.5, 41.0, 3.0}) {
    s.insertionForce = f;
    r.observe(s);
  }
  EXPECT_EQ(r.endTask(model::Task::HotStab, s).peakInsertionForce, 41.0);
  r.beginTask(model::Task::HotStab);  // each task starts from nothing
  s.insertionForce = 2.0;
  EXPECT_EQ(r.endTask(model::Task::HotStab, s).peakInsertionForce, 2.0);
}

TEST(Referee, ContactsLimitsAndFaultsFailTheTask) {
  const auto w = tank();
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::Valve));
  s.valveAngle = w->spec.panel.valve.range;
  r.beginTask(model::Task::Valve);
  r.observe(s);
  s.valveAngle = 0.0;
  s.armContact = true;
  s.contactDescription = "part3–panel";
  s.time = 12.5;
  const sim::Verdict v = r.endTask(model::Task::Valve, s);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason, "the arm touched the panel or a device it was not handling (part3–panel) at t = 12.50 s");
  EXPECT_TRUE(v.contact);
  r.beginTask(model::Task::Valve);
  s.armContact = false;
  s.q[1] = w->arm.armJoint(1).upper + 0.05;
  const sim::Verdict limit = r.endTask(model::Task::Valve, s);
  EXPECT_NE(limit.reason.find("joint Shoulder"), std::string::npos);
  EXPECT_FALSE(limit.contact);
}

TEST(Referee, AContactWithAPanelObstacleNamesTheObstacle) {
  const auto w = model::loadWorld(std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / "tank_obstacle.yaml", PANELSIM_SOURCE_DIR);
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::Valve));
  r.beginTask(model::Task::Valve);
  s.armContact = true;
  s.contactDescription = "part4_jaw1–protective_bar";
  s.time = 3.0;
  r.observe(s);
  const sim::Verdict v = r.endTask(model::Task::Valve, s);
  EXPECT_EQ(v.reason, "the arm touched the obstacle protective_bar (part4_jaw1–protective_bar) at t = 3.00 s");
  EXPECT_TRUE(v.contact);
  ASSERT_EQ(r.contacts().size(), 1u);
  EXPECT_EQ(r.contacts()[0].pair, "part4_jaw1–protective_bar");
}

TEST(Referee, WaypointErrorsCompareTruthWithBeliefAndTarget) {
  const auto w = tank();
  sim::Referee r(w);
  // Put the arm exactly on the valve's manipulation waypoint (true world = world file here).
  const core::Vec3 target = w->waypointInBase(model::Task::Valve, w->task(model::Task::Valve).waypointOffset("manipulation"));
  const auto solutions = w->robot->analyticIk->solve(target, 0.0);
  ASSERT_FALSE(solutions.empty());
  const model::TrueState s = restState(*w, solutions.front());
  r.waypoint(model::Task::Valve, "manipulation", target + core::Vec3(0.0, 0.03, 0.04), s);
  ASSERT_EQ(r.waypointErrors().size(), 1u);
  EXPECT_NEAR(r.waypointErrors()[0].believedError, 0.05, 1e-9);
  EXPECT_NEAR(r.waypointErrors()[0].targetError, 0.0, 1e-9);
}

TEST(Referee, RecordsEachContactAsItBeginsWithItsPairAndPoint) {
  const auto w = tank();
  sim::Referee r(w);
  model::TrueState s = restState(*w, w->initialArmPosture(model::Task::Valve));
  r.beginTask(model::Task::Valve);
  r.observe(s);
  const auto touch = [&](double t, const std::string& pair) {
    s.time = t;
    s.armContact = !pair.empty();
    s.contactDescription = pair;
    s.contactPoint = core::Vec3(t, 0.0, 0.0);
    r.observe(s);
  };
  touch(1.00, "part3–panel");
  touch(1.02, "part3–panel");  // held: the same contact
  touch(1.04, "part4_jaw1–socket");
  touch(1.06, "");
  touch(1.08, "part3–panel");  // again, after a break
  ASSERT_EQ(r.contacts().size(), 3u);
  EXPECT_EQ(r.contacts()[0].pair, "part3–panel");
  EXPECT_DOUBLE_EQ(r.contacts()[0].time, 1.00);
  EXPECT_DOUBLE_EQ(r.contacts()[0].wPoint.x(), 1.00);
  EXPECT_EQ(r.contacts()[1].pair, "part4_jaw1–socket");
  EXPECT_DOUBLE_EQ(r.contacts()[2].time, 1.08);
  // The first of them is also the task's failure.
  const sim::Verdict v = r.endTask(model::Task::Valve, s);
  EXPECT_FALSE(v.success);
  EXPECT_NE(v.reason.find("part3–panel"), std::string::npos) << v.reason;
}
