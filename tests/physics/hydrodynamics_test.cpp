// The water's loads against closed form: the docked vehicle's static offset under a steady
// current (drag / stiffness, and the current's moment from the centre of pressure), the dock's
// natural frequency and decay, the terminal velocity of the undocked vehicle, and no load on a body
// moving with the water (steady or accelerating). Tolerances are stated at each check.
#include <gtest/gtest.h>

#include <cmath>

#include "model/collision_pairs.hpp"
#include "model/kinematics.hpp"
#include "physics/hydrodynamics.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;

namespace {

// The mass Bullet moves with the docked vehicle when the arm is held rigid: the vehicle's and its
// added mass, and every moving link's with its added mass (C_a·ρ·volume of its meshes). Written out
// here from the model, independently of VehicleArm.
double movingMass(const model::World& w) {
  double mass = w.spec.vehicle.mass + w.spec.vehicle.addedMass;
  for (const model::Link& link : w.arm.links) {
    const int l = w.arm.linkIndex(link.name);
    if (!model::linkMoves(w.arm, l)) continue;
    double volume = 0.0;
    for (const auto& g : link.collisions) volume += g.mesh.volume();
    mass += link.inertial.mass + w.spec.physics.addedMassCoefficient * w.spec.current.waterDensity * volume;
  }
  return mass;
}

}  // namespace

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

TEST(Dock, ASteadyCurrentDisplacesTheBaseByDragOverStiffnessAndTiltsItByTheMomentAboutTheDock) {
  // The vehicle's own loads only (no drag on the arm links), so the prediction is exact: the
  // quadratic damping on the relative velocity, D_q u² (no second drag), over the dock's stiffness;
  // the centre of pressure 0.3 m below the dock point turns the vehicle by its moment over the
  // dock's angular stiffness plus the hydrostatic restoring m·g·BG (BG = 0.05 m).
  const double u = 0.5, drop = 0.3;
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.mode", "docked"},
                                                   {"current.model", "constant"},
                                                   {"current.speed", std::to_string(u)},
                                                   {"vehicle.pressure_centre", "[0, 0, " + std::to_string(-drop) + "]"},
                                                   {"physics.link_drag_coefficient", "0"}});
  physics::PhysicsWorld physics(world, 3);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(test::hold(*world));
  test::run(physics, 30.0);
  const model::VehicleSpec& v = world->spec.vehicle;
  const double force = v.linearDampingLinear * u + v.quadraticDampingLinear * u * u;
  const double offset = force / v.dock.linearStiffness;
  const double restoring = v.mass * world->spec.physics.gravity * (v.buoyancyCentre - v.com).z();
  // The drag along +x acting below the dock point turns the vehicle about −y.
  const double pitch = -drop * force / (v.dock.angularStiffness + restoring);
  const model::TrueState& s = physics.state();
  EXPECT_NEAR(s.baseDisplacement.x(), offset, 0.02 * offset);  // 2%: the pitch moves the dock point a little
  EXPECT_LT(std::abs(s.baseDisplacement.y()), 0.02 * offset);
  const core::Vec3 theta = core::rotationLog(world->spec.vehicle.wMa.linear().transpose() * s.wMa.linear());
  EXPECT_NEAR(theta.y(), pitch, 0.03 * std::abs(pitch));  // 3%
  EXPECT_LT(s.vehicleTwist.norm(), 1e-4);       // settled
}

TEST(Dock, RingsAtItsNaturalFrequencyAndDecaysAsItsDampingRatioSays) {
  // A 2 mm step of the dock's anchor along x: m ẍ + c ẋ + k x = k d, with m the whole moving mass
  // (vehicle and arm with their added masses; the arm held rigid) and c the dock's damping (the
  // water's quadratic damping is ~0.1% of it at these speeds). The rotations are stiffened so that
  // the arm hanging below does not couple pitch in. Closed form: first peak at π/ω_d, overshoot
  // exp(−ζπ/√(1−ζ²)).
  const double step = 0.002;
  const auto world = test::loadWorld(
      "tank.yaml", {{"vehicle.mode", "docked"},
                    {"vehicle.dock.angular_stiffness", "1e5"},
                    {"vehicle.dock.angular_damping", "2000"},
                    {"perturbation.kind", "displacement"},
                    {"perturbation.table", "[{t: 0, values: [" + std::to_string(step) + ", 0, 0, 0, 0, 0]}]"}});
  const model::DockSpec& dock = world->spec.vehicle.dock;
  const double m = movingMass(*world), k = dock.linearStiffness, c = dock.linearDamping + world->spec.vehicle.linearDampingLinear;
  const double wn = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m)), wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double peakTime = M_PI / wd, overshoot = std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));

  physics::PhysicsWorld physics(world, 3);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(test::hold(*world));
  double peak = 0.0, atPeak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    physics.step();
    const double x = physics.state().baseDisplacement.x();
    if (x > peak) {
      peak = x;
      atPeak = physics.state().time;
    }
  }
  EXPECT_NEAR(atPeak, peakTime, 0.02 * peakTime);                       // 2%: the frequency
  EXPECT_NEAR(peak / step - 1.0, overshoot, 0.05 * overshoot);          // 5%: the decay
  EXPECT_NEAR(physics.state().baseDisplacement.x(), step, 0.01 * step); // and it settles on the anchor
}

TEST(Dock, AnUndockedVehiclePushedSteadilyReachesItsTerminalVelocity) {
  // A free vehicle (a dock of no stiffness nor damping) pushed by 100 N along −x (away from the
  // panel): D_L v + D_q v² = F.
  const double push = -100.0;
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.mode", "docked"},
                                                   {"vehicle.dock.linear_stiffness", "1e-9"},
                                                   {"vehicle.dock.linear_damping", "0"},
                                                   {"perturbation.kind", "wrench"},
                                                   {"perturbation.table", "[{t: 0, values: [" + std::to_string(push) + ", 0, 0, 0, 0, 0]}]"},
                                                   {"physics.link_drag_coefficient", "0"}});
  const model::VehicleSpec& v = world->spec.vehicle;
  const double dl = v.linearDampingLinear, dq = v.quadraticDampingLinear;
  const double terminal = -(-dl + std::sqrt(dl * dl + 4.0 * dq * -push)) / (2.0 * dq);
  physics::PhysicsWorld physics(world, 3);
  physics.placeArm(world->initialArmPosture(model::Task::Valve), 0.0);
  physics.setCommands(test::hold(*world));
  test::run(physics, 15.0);  // the time constant m / (2 D_q v) is under 1 s
  EXPECT_NEAR(physics.state().vehicleTwist.x(), terminal, 0.01 * -terminal);  // 1%
}

TEST(Hydrodynamics, NoLoadOnABodyMovingWithTheWaterAndTheWaterItsAccelerationOnOne) {
  const auto world = test::loadWorld("tank.yaml");
  const double density = world->spec.current.waterDensity;
  const physics::HydroBody body = physics::vehicleHydroBody(world->spec.vehicle, density);
  const core::Pose wMa = core::makePose({0.3, -0.2, 0.1}, {0.1, -0.05, 0.3});
  const core::Vec3 u(0.4, -0.3, 0.1);
  // Steady current, the body moving with it: no load at all.
  const physics::Wrench steady = physics::hydrodynamicWrench(body, wMa, u, core::Vec3::Zero(), {u, core::Vec3::Zero(), density});
  EXPECT_LT(steady.force.norm(), 1e-12);
  EXPECT_LT(steady.torque.norm(), 1e-12);
  // Accelerating current: the force is (ρ∇ + a)·u̇ = (m + a)·u̇ for this neutral body, exactly what
  // Bullet needs to accelerate its mass and added mass with the water: no net force in the water's
  // frame, so it keeps moving with it.
  const core::Vec3 du(0.2, 0.05, -0.1);
  const physics::Wrench accelerating = physics::hydrodynamicWrench(body, wMa, u, core::Vec3::Zero(), {u, du, density});
  EXPECT_LT((accelerating.force - (body.mass + body.addedMass) * du).norm(), 1e-9);
  // Neutral: weight and buoyancy cancel, leaving the restoring moment of BG.
  const physics::Wrench restoring = physics::restoringWrench(body, wMa, density, 9.81);
  EXPECT_LT(restoring.force.norm(), 1e-9);
}

TEST(Hydrodynamics, DampingOpposesTheRelativeVelocityAtTheCentreOfPressure) {
  const auto world = test::loadWorld("tank.yaml", {{"vehicle.pressure_centre", "[0.1, 0, -0.2]"}});
  const double density = world->spec.current.waterDensity;
  const physics::HydroBody body = physics::vehicleHydroBody(world->spec.vehicle, density);
  const core::Pose wMa = core::makePose({0, 0, 0}, {0, 0, 0.3});
  const physics::Flow still{core::Vec3::Zero(), core::Vec3::Zero(), density};
  const physics::Wrench through = physics::hydrodynamicWrench(body, wMa, {0.3, -0.2, 0.1}, {0.1, 0, -0.2}, still);
  EXPECT_LT(through.force.dot(core::Vec3(0.3, -0.2, 0.1)), 0.0);
  // A pure spin: the rotational damping opposes it, and the centre of pressure's own motion adds
  // a force there, whose moment about the origin is its lever across it.
  const physics::Wrench spin = physics::hydrodynamicWrench(body, wMa, core::Vec3::Zero(), {0, 0, 0.5}, still);
  EXPECT_LT(spin.torque.z(), 0.0);
  const core::Vec3 lever = wMa.linear() * body.centreOfPressure;
  const core::Vec3 wRotational = wMa.linear() * core::Vec3(0, 0, -(body.linearDamping[5] + body.quadraticDamping[5] * 0.5) * 0.5);
  EXPECT_LT((spin.torque - wRotational - lever.cross(spin.force)).norm(), 1e-9);
  // The current on a still body: the same damping with the sign of the flow.
  const physics::Wrench pushed = physics::hydrodynamicWrench(body, wMa, core::Vec3::Zero(), core::Vec3::Zero(),
                                                             {{0.5, 0, 0}, core::Vec3::Zero(), density});
  EXPECT_GT(pushed.force.x(), 0.0);
  const physics::Wrench dock = physics::dockWrench(world->spec.vehicle.dock, core::makePose({0.01, 0, 0}, {0, 0, 0.02}), core::Pose::Identity(),
                                                   core::Vec3::Zero(), core::Vec3::Zero());
  EXPECT_NEAR(dock.force.x(), -world->spec.vehicle.dock.linearStiffness * 0.01, 1e-9);
  EXPECT_NEAR(dock.torque.z(), -world->spec.vehicle.dock.angularStiffness * 0.02, 1e-9);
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
