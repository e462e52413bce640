// A device as a free body in the water, against closed form: the hot-stab connector sinking along
// its axis reaches the terminal velocity where drag carries its net weight; made neutrally buoyant
// and let go with an oscillating current, it moves with the water.
#include "physics/device_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;


TEST(DeviceBody, TheConnectorSinksAtTheTerminalVelocityOfItsNetWeightOverItsDrag) {
  // Axis vertical: the drag across the 50 mm × 50 mm box around it, ½ρC_dA v² = (m − ρV)g.
  const auto world = test::loadWorld("tank.yaml");
  const model::PhysicsSpec& physics = world->spec.physics;
  const double density = world->spec.current.waterDensity, mass = world->spec.panel.hotstab.mass;
  physics::ShapeStore shapes;
  physics::DeviceBody connector(world->connectorMesh, mass, core::Pose::Identity(), physics, density, shapes);
  test::BareWorld free;
  free.dynamics.addRigidBody(&connector.body());
  const Eigen::AlignedBox3d box = world->connectorMesh.bounds();
  const double area = box.sizes().x() * box.sizes().y();
  const double netWeight = (mass - density * world->connectorMesh.volume()) * physics.gravity;
  const double terminal = std::sqrt(2.0 * netWeight / (density * physics.linkDragCoefficient * area));
  const physics::Flow still{core::Vec3::Zero(), core::Vec3::Zero(), density};
  for (int i = 0; i < 5000; ++i) {
    connector.applyLoads(still, physics.gravity, core::Vec3::Zero(), core::Vec3::Zero());
    free.dynamics.stepSimulation(1e-3, 0, 1e-3);
  }
  const core::Vec3 v = physics::toEigen(connector.body().getLinearVelocity());
  EXPECT_NEAR(-v.z(), terminal, 0.01 * terminal);  // 1%
  EXPECT_LT(v.head<2>().norm(), 1e-6 * terminal);   // straight down: no torque turned it
  free.dynamics.removeRigidBody(&connector.body());
}

TEST(DeviceBody, ANeutralBodyLetGoInAnOscillatingCurrentMovesWithTheWater) {
  // u(t) = A sin(ωt) along y; the body starts at the water's velocity. With the Froude–Krylov and
  // added-mass force (ρV + a)u̇ on a body of mass ρV it accelerates with the water, so the damping
  // never has a relative velocity to act on. Without that force it would lag (its added mass
  // against the damping): the check is that the lag stays below 0.5% of the amplitude.
  const auto world = test::loadWorld("tank.yaml");
  const model::PhysicsSpec& physics = world->spec.physics;
  const double density = world->spec.current.waterDensity;
  const double neutral = density * world->connectorMesh.volume();
  physics::ShapeStore shapes;
  physics::DeviceBody body(world->connectorMesh, neutral, core::Pose::Identity(), physics, density, shapes);
  test::BareWorld free;
  free.dynamics.addRigidBody(&body.body());
  const double amplitude = 0.3, omega = 2.0 * M_PI / 4.0, dt = 1e-3;
  double worst = 0.0;
  for (int i = 0; i < 8000; ++i) {
    const double t = i * dt;
    // The flow at the middle of the step, as the body's loads see it across it.
    const physics::Flow flow{{0, amplitude * std::sin(omega * (t + dt / 2)), 0}, {0, amplitude * omega * std::cos(omega * (t + dt / 2)), 0}, density};
    if (i == 0) body.body().setLinearVelocity(btVector3(0, 0, 0));
    body.applyLoads(flow, physics.gravity, core::Vec3::Zero(), core::Vec3::Zero());
    free.dynamics.stepSimulation(dt, 0, dt);
    const core::Vec3 v = physics::toEigen(body.body().getLinearVelocity());
    worst = std::max(worst, (v - core::Vec3(0, amplitude * std::sin(omega * (t + dt)), 0)).norm());
  }
  EXPECT_LT(worst, 0.005 * amplitude);
  free.dynamics.removeRigidBody(&body.body());
}
