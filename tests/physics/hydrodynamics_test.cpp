// The docked vehicle: at rest in still water, displaced by a steady current as drag and dock
// stiffness predict, rocked by a scripted perturbation.
#include <gtest/gtest.h>

#include "model/kinematics.hpp"
#include "physics/hydrodynamics.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;

TEST(Dock, WithNoCurrentTheDockedBaseStaysAtRest) {
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.mode", "docked"}});
  physics::PhysicsWorld physics(world, 3);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(test::hold(*world));
  test::run(physics, 20.0);
  const model::TrueState& s = physics.state();
  EXPECT_LT(s.baseDisplacement.norm(), 1e-4);
  EXPECT_LT(s.vehicleTwist.norm(), 1e-4);
  EXPECT_LT(core::rotationAngleBetween(s.wMa.linear(), world->spec.vehicle.wMa.linear()), 1e-4);
  // Where the dock holds it: the arm's links are where the kinematics put them from the rest pose.
  std::vector<core::Pose> bMl;
  model::linkPoses(world->arm, s.q, s.jaw, bMl);
  for (std::size_t l = 0; l < bMl.size(); ++l) {
    EXPECT_LT((s.wMl[l].translation() - (world->wMb() * bMl[l]).translation()).norm(), 1e-3) << world->arm.links[l].name;
  }
}

TEST(Dock, ASteadyCurrentDisplacesTheBaseByDragOverStiffness) {
  // The vehicle's own loads only (no drag on the arm links), so the prediction is exact:
  // x = (½ρC_dA_x + D_q) u² / k.
  const double u = 0.5;
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.mode", "docked"},
                                                   {"current.model", "constant"},
                                                   {"current.speed", std::to_string(u)},
                                                   {"physics.link_drag_coefficient", "0"}});
  physics::PhysicsWorld physics(world, 3);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(test::hold(*world));
  test::run(physics, 30.0);
  const model::VehicleSpec& v = world->spec.vehicle;
  const double force = (0.5 * world->spec.current.waterDensity * v.dragCoefficient * v.projectedArea.x() + v.quadraticDampingLinear) * u * u;
  const double predicted = force / v.dock.linearStiffness;
  const model::TrueState& s = physics.state();
  EXPECT_NEAR(s.baseDisplacement.x(), predicted, 0.05 * predicted);
  EXPECT_LT(std::abs(s.baseDisplacement.y()), 0.05 * predicted);
  EXPECT_LT(s.vehicleTwist.head<3>().norm(), 1e-4);  // settled
}

TEST(Dock, TheHydrodynamicLoadsOpposeMotionThroughTheWater) {
  const auto world = test::loadWorld("tank.yaml");
  const model::VehicleSpec& v = world->spec.vehicle;
  const core::Pose wMa = core::makePose({0, 0, 0}, {0, 0, 0.3});
  // Moving with the water: no load.
  const physics::Wrench along = physics::vehicleHydrodynamics(v, 1025.0, wMa, {0.2, 0.1, 0}, {0, 0, 0}, {0.2, 0.1, 0});
  EXPECT_LT(along.force.norm(), 1e-12);
  // Moving through still water: the load opposes the velocity on each axis, the torque the spin.
  const physics::Wrench through = physics::vehicleHydrodynamics(v, 1025.0, wMa, {0.3, -0.2, 0.1}, {0.1, 0, -0.2}, {0, 0, 0});
  EXPECT_LT(through.force.dot(core::Vec3(0.3, -0.2, 0.1)), 0.0);
  EXPECT_LT(through.torque.dot(core::Vec3(0.1, 0, -0.2)), 0.0);
  const physics::Wrench dock = physics::dockWrench(v.dock, core::makePose({0.01, 0, 0}, {0, 0, 0.02}), core::Pose::Identity(),
                                                   core::Vec3::Zero(), core::Vec3::Zero());
  EXPECT_NEAR(dock.force.x(), -v.dock.linearStiffness * 0.01, 1e-9);
  EXPECT_NEAR(dock.torque.z(), -v.dock.angularStiffness * 0.02, 1e-9);
}

TEST(Dock, AScriptedWrenchRocksTheBaseAndADisplacementMovesIt) {
  const auto rocked = test::loadWorld("tank_perturbed.yaml");
  physics::PhysicsWorld a(rocked, 3);
  a.placeArm(rocked->initialArmPosture(model::Task::Valve), 0.0);
  a.setCommands(test::hold(*rocked));
  double largest = 0.0;
  for (int i = 0; i < 100; ++i) {
    test::run(a, 0.1);
    largest = std::max(largest, a.state().baseDisplacement.head<2>().norm());
  }
  // 40 N on 5000 N/m is 8 mm static; the dock's damping and inertia change it a little.
  EXPECT_GT(largest, 0.004);
  EXPECT_LT(largest, 0.03);

  const auto moved = test::loadWorld(
      "tank.yaml", {{"perturbation.kind", "displacement"}, {"perturbation.table", "[{t: 0, values: [0, 0, 0, 0, 0, 0]}, {t: 1, values: [0, 0.02, 0, 0, 0, 0]}]"}});
  physics::PhysicsWorld b(moved, 3);
  b.setCommands(test::hold(*moved));
  test::run(b, 2.0);
  EXPECT_NEAR(b.state().baseDisplacement.y(), 0.02, 1e-9);  // the fixed base follows the script
}
