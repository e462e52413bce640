#include "physics/vehicle_arm.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "model/kinematics.hpp"
#include "physics/test_support.hpp"

using namespace panelsim;

TEST(VehicleArm, LinkPosesAgreeWithTheModelsKinematics) {
  // Two routes to the same frames: Bullet's multibody (principal frames, merged fixed links) and
  // the model's direct kinematics from the URDF.
  const auto world = test::loadWorld("tank.yaml");
  core::RandomStream rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    physics::PhysicsWorld physics(world, 1);
    model::JointVector q(world->arm.dof());
    for (int i = 0; i < world->arm.dof(); ++i) q[i] = rng.uniform(world->arm.armJoint(i).lower, world->arm.armJoint(i).upper);
    const double jaw = rng.uniform(0.0, 0.7);
    physics.placeArm(q, jaw);
    std::vector<core::Pose> bMl;
    model::linkPoses(world->arm, q, jaw, bMl);
    const model::TrueState& s = physics.state();
    for (std::size_t l = 0; l < bMl.size(); ++l) {
      const core::Pose expected = world->wMb() * bMl[l];
      EXPECT_LT((s.wMl[l].translation() - expected.translation()).norm(), 1e-9) << world->arm.links[l].name;
      EXPECT_LT(core::rotationAngleBetween(s.wMl[l].linear(), expected.linear()), 1e-9) << world->arm.links[l].name;
    }
    EXPECT_LT((s.wMa.translation() - world->spec.vehicle.wMa.translation()).norm(), 1e-12);
    EXPECT_NEAR(s.jaw, jaw, 1e-12);
    for (int i = 0; i < world->arm.dof(); ++i) EXPECT_NEAR(s.q[i], q[i], 1e-12);
  }
}

TEST(VehicleArm, HeldJointsStayAtTheirPostureAndTheJawMimicFollows) {
  const auto world = test::loadWorld("tank.yaml");
  physics::PhysicsWorld physics(world, 1);
  const model::JointVector q0 = world->initialArmPosture(model::Task::Valve);
  physics.placeArm(q0, 0.0);
  physics.setCommands(test::hold(*world, 0.6));
  test::run(physics, 2.0);
  const model::TrueState& s = physics.state();
  EXPECT_LT((s.q - q0).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_NEAR(s.jaw, 0.6 * world->spec.arm.jawOpenAngle, 5e-3);
  // The mimic jaw mirrors the driven one (same opening about its own axis).
  std::vector<core::Pose> bMl;
  model::linkPoses(world->arm, s.q, s.jaw, bMl);
  const int jaw2 = world->arm.linkIndex("part4_jaw2");
  const core::Pose expected = world->wMb() * bMl[jaw2];
  EXPECT_LT((s.wMl[jaw2].translation() - expected.translation()).norm(), 1e-3);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
}
