// The valve: breakaway and viscous friction (torque applied straight to the handle), and turned
// by the jaws through contacts, up to its end stop where the wrist torque rises.
#include "physics/valve.hpp"

#include <gtest/gtest.h>

#include "physics/test_support.hpp"

using namespace panelsim;

namespace {
std::shared_ptr<const model::World> tank() {
  static const auto world = test::loadWorld("tank.yaml");
  return world;
}
}  // namespace

TEST(Valve, DoesNotMoveBelowBreakawayAndTurnsAboveIt) {
  const auto world = tank();
  const model::ValveSpec& v = world->spec.panel.valve;
  {
    physics::PhysicsWorld physics(world, 1);
    physics.setValveTorque(0.9 * v.breakawayTorque);
    test::run(physics, 2.0);
    EXPECT_LT(std::abs(physics.state().valveAngle), 1e-4);
  }
  {
    // Above breakaway it accelerates to where viscous friction takes the rest: ω = (τ − τ_b) / c.
    physics::PhysicsWorld physics(world, 1);
    const double torque = 1.3 * v.breakawayTorque;
    physics.setValveTorque(torque);
    test::run(physics, 0.5);
    EXPECT_GT(physics.state().valveAngle, 0.05);
    EXPECT_NEAR(physics.state().valveVelocity, (torque - v.breakawayTorque) / v.viscousFriction,
                0.03 * (torque - v.breakawayTorque) / v.viscousFriction);
    // ...until the open stop holds it.
    test::run(physics, 10.0);
    EXPECT_NEAR(physics.state().valveAngle, v.range, 0.01);
    EXPECT_LT(std::abs(physics.state().valveVelocity), 1e-3);
  }
}

TEST(Valve, TheJawsTurnItOpenAndAtTheStopTheWristTorqueCrossesTheThreshold) {
  const auto world = tank();
  const model::ControllerSpec& controller = world->spec.controller;
  const double threshold = controller.currentThreshold * world->spec.arm.torqueConstant[3];
  physics::PhysicsWorld physics(world, 1);
  physics.placeArm(test::postureAt(*world, model::Task::Valve, world->task(model::Task::Valve).waypointOffset("pre_manipulation")),
                   controller.valveGripper * world->spec.arm.jawOpenAngle);
  // Approach with the jaws half open, the T-bar between them.
  const double miss = test::driveTo(physics, model::Task::Valve, world->task(model::Task::Valve).waypointOffset("manipulation"),
                                    controller.valveGripper, 4.0);
  ASSERT_LT(miss, 0.005);
  ASSERT_FALSE(physics.state().armContact) << physics.state().contactDescription;
  ASSERT_LT(std::abs(physics.state().valveAngle), 1e-3);

  // Turn the wrist right (open) at the controller's speed, reading the torque as the sensor does,
  // once per control tick.
  model::Commands turn = test::hold(*world, controller.valveGripper);
  turn.jointVelocity[3] = controller.wristVelocity;
  physics.setCommands(turn);
  const int stepsPerTick = static_cast<int>(std::lround(1.0 / world->spec.rates.controlHz / physics.timeStep()));
  double maxWhileTurning = 0.0, crossedAtAngle = -1.0;
  for (int tick = 0; tick < 200 && crossedAtAngle < 0.0; ++tick) {
    physics.step(stepsPerTick);
    const model::TrueState& s = physics.state();
    if (std::abs(s.torque[3]) > threshold) {
      crossedAtAngle = s.valveAngle;
    } else if (s.valveAngle > 0.05 && s.valveAngle < world->spec.panel.valve.range - 0.05) {
      maxWhileTurning = std::max(maxWhileTurning, std::abs(s.torque[3]));
    }
  }
  const model::TrueState& s = physics.state();
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  // The threshold is crossed only at the open stop, not while the valve turns.
  EXPECT_NEAR(crossedAtAngle, world->spec.panel.valve.range, 0.03);
  EXPECT_GT(maxWhileTurning, world->spec.panel.valve.breakawayTorque);  // it took real torque to turn
  EXPECT_LT(maxWhileTurning, threshold);
  EXPECT_LT(s.q[3], controller.rightLimit);

  // Turn left (close): the jaws cross their play and push it back to the closed stop.
  turn.jointVelocity[3] = -controller.wristVelocity;
  physics.setCommands(turn);
  for (int tick = 0; tick < 400 && !(std::abs(physics.state().torque[3]) > threshold && physics.state().valveAngle < 0.1); ++tick) {
    physics.step(stepsPerTick);
  }
  EXPECT_NEAR(physics.state().valveAngle, 0.0, 0.03);
  EXPECT_GT(physics.state().q[3], controller.leftLimit);
}
