// The whole scene: energy of a passive arm, no NaN in rough worlds, bit-identical repeats, rays.
#include "physics/physics_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cstring>

#include "physics/test_support.hpp"

using namespace panelsim;

namespace {

// Every number of a TrueState, in order, for bit-for-bit comparison.
std::vector<double> numbers(const model::TrueState& s) {
  std::vector<double> out{s.time, s.jaw, s.jawVelocity, s.jawTorque, s.valveAngle, s.valveVelocity, s.connectorDepth};
  const auto add = [&](const auto& m) { out.insert(out.end(), m.data(), m.data() + m.size()); };
  add(s.wMa.matrix());
  add(s.vehicleTwist);
  add(s.baseDisplacement);
  add(s.currentVelocity);
  add(s.q);
  add(s.qdot);
  add(s.torque);
  add(s.wMh.matrix());
  for (const auto& M : s.wMl) add(M.matrix());
  return out;
}

}  // namespace

TEST(PhysicsWorld, APassiveArmsEnergyDoesNotGrowOver60Seconds) {
  // Limp motors, a posture away from the panel: the arm swings under its net weight and the
  // current's drag on its links (still water: only the drag's losses).
  const auto world = test::loadWorld("tank.yaml");
  physics::PhysicsWorld physics(world, 1);
  model::JointVector q = world->initialArmPosture(model::Task::HotStab);
  q[1] = 0.2;  // shoulder raised: it falls
  physics.placeArm(q, 0.3);
  physics.setMotorsEnabled(false);
  const double start = physics.mechanicalEnergy();
  double highest = start;
  for (int i = 0; i < 600; ++i) {
    test::run(physics, 0.1);
    highest = std::max(highest, physics.mechanicalEnergy());
  }
  EXPECT_TRUE(physics.state().fault.empty()) << physics.state().fault;
  EXPECT_LE(highest, start + 1e-3 * std::abs(start) + 1e-3);
  EXPECT_LT(physics.mechanicalEnergy(), start);  // it did swing and lose something
}

TEST(PhysicsWorld, NothingBecomesNaNInAGustyHarbourWithABusyArm) {
  const auto world = test::loadWorld("harbour.yaml", {{"perturbation.sinusoids", "[{axis: yaw, amplitude: 20, period: 3}]"}});
  physics::PhysicsWorld physics(world, 9);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  model::Commands c = test::hold(*world, 1.0);
  for (int tick = 0; tick < 1500; ++tick) {  // 30 s of a joint sweep while the gripper opens and shuts
    for (int i = 0; i < world->arm.dof(); ++i) c.jointVelocity[i] = 0.4 * std::sin(0.2 * tick + i);
    c.gripper = (tick / 100) % 2 ? 0.0 : 1.0;
    physics.setCommands(c);
    physics.step(20);
    ASSERT_TRUE(physics.state().fault.empty()) << physics.state().fault;
  }
  for (double v : numbers(physics.state())) ASSERT_TRUE(std::isfinite(v));
}

TEST(PhysicsWorld, TheSameSeedGivesABitIdenticalTrueStateAfter10000Steps) {
  const auto world = test::loadWorld("harbour.yaml");
  const auto runTrial = [&](std::uint64_t seed) {
    physics::PhysicsWorld physics(world, seed);
    physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.3);
    model::Commands c = test::hold(*world, 0.5);
    for (int tick = 0; tick < 500; ++tick) {
      c.jointVelocity[0] = 0.2 * std::sin(0.05 * tick);
      c.jointVelocity[3] = 0.5 * std::cos(0.03 * tick);
      physics.setCommands(c);
      physics.step(20);
    }
    return numbers(physics.state());
  };
  const std::vector<double> a = runTrial(77), b = runTrial(77), other = runTrial(78);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(a, other);  // and the seed matters (the current's gusts)
}

TEST(PhysicsWorld, RaysSeeThePanelAndIgnoreWhatTheyAreToldTo) {
  const auto world = test::loadWorld("tank.yaml");
  physics::PhysicsWorld physics(world, 1);
  const core::Pose& wMp = world->spec.panel.wMp;
  // Through the board, from in front of it to behind it.
  const core::Vec3 front = wMp * core::Vec3(0.3, 0.3, 0.2), back = wMp * core::Vec3(0.3, 0.3, -0.2);
  EXPECT_TRUE(physics.rayBlocked(front, back));
  EXPECT_FALSE(physics.rayBlocked(front, back, {"panel"}));
  // To a point on the face: the target's own surface does not block it.
  EXPECT_FALSE(physics.rayBlocked(front, wMp * core::Vec3(0.3, 0.3, 0.0)));
  // In open water, nothing.
  EXPECT_FALSE(physics.rayBlocked(wMp * core::Vec3(0.3, 0.3, 0.2), wMp * core::Vec3(-0.3, 0.3, 0.2)));
  // The gripper marker's sight line from the arm camera, ignoring the marker's own jaw.
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  const model::TrueState& s = physics.state();
  const int jaw2 = world->arm.linkIndex("part4_jaw2");
  const core::Vec3 marker = s.wMl[jaw2] * world->spec.markers[0].pose.translation();
  const core::Vec3 camera = world->wMb() * world->spec.cameras[0].pose.translation();
  EXPECT_FALSE(physics.rayBlocked(camera, marker, {"part4_jaw2", "vehicle"}));
  EXPECT_THROW(physics.rayBlocked(camera, marker, {"no_such_body"}), std::invalid_argument);
}

TEST(PhysicsWorld, APanelObstacleIsAStaticBodyThatEveryArmLinkMeets) {
  const auto world = test::loadWorld("tank_obstacle.yaml");
  physics::PhysicsWorld physics(world, 1);
  // Across the bar (a 3 cm rod along its frame's x, 20 cm in front of the board), up the panel.
  const core::Pose wMx = world->spec.panel.wMp * world->spec.panel.obstacles[0].pMx;
  const core::Vec3 above = wMx * core::Vec3(0.0, 0.1, 0.0), below = wMx * core::Vec3(0.0, -0.1, 0.0);
  EXPECT_TRUE(physics.rayBlocked(above, below));
  EXPECT_FALSE(physics.rayBlocked(above, below, {"protective_bar"}));
  // Every arm link with geometry may touch it, the vehicle's part0 casing included.
  const std::vector<std::string> pairs = physics.obstaclePairs();
  EXPECT_EQ(pairs.size(), 7u);
  EXPECT_EQ(std::count(pairs.begin(), pairs.end(), "part3–protective_bar"), 1);
  EXPECT_EQ(std::count(pairs.begin(), pairs.end(), "part0–protective_bar"), 1);
  // Steps without it stay still: it is fixed.
  physics.step(100);
  EXPECT_FALSE(physics.rayBlocked(above, below, {"protective_bar"}));
  EXPECT_TRUE(physics.rayBlocked(above, below));
  EXPECT_TRUE(physics::PhysicsWorld(test::loadWorld("tank.yaml"), 1).obstaclePairs().empty());
}

TEST(PhysicsWorld, PlacingTheArmIsForInitialisationOnly) {
  const auto world = test::loadWorld("tank.yaml");
  physics::PhysicsWorld physics(world, 1);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.step();
  EXPECT_THROW(physics.placeArm(world->initialArmPosture(model::Task::HotStab), 0.0), std::logic_error);
}
