#pragma once
// Shared fixtures of the physics tests: worlds built from the shipped files with overrides.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/world.hpp"
#include "physics/physics_world.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

inline std::shared_ptr<const model::World> loadWorld(const std::string& file, const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(sourceDir() / "worlds" / file, sourceDir(), overrides);
}

// Commands that hold every joint still with the gripper at `gripper`.
inline model::Commands hold(const model::World& world, double gripper = 0.0) {
  model::Commands c;
  c.jointVelocity = model::JointVector::Zero(world.arm.dof());
  c.gripper = gripper;
  return c;
}

// A bare Bullet world for one body at a time (no gravity: weights and buoyancies are the bodies'
// own loads).
struct BareWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &configuration};
  BareWorld() { dynamics.setGravity(btVector3(0, 0, 0)); }
};

// Steps for `seconds` of simulated time.
inline void run(physics::PhysicsWorld& physics, double seconds) {
  physics.step(static_cast<int>(std::lround(seconds / physics.timeStep())));
}

// A joint posture that puts the tool at `offset` along the task object's z axis, oriented as the
// object frame (for the valve: the T-bar lies across the jaws).
inline model::JointVector postureAt(const model::World& world, model::Task task, double offset) {
  // The object frame is the grasp orientation (src/core/frames.hpp): jaws opening up and down.
  const core::Pose bMo = world.bMo(task);
  const model::IkResult r = model::solvePoseIk(world.arm, core::poseFromRt(bMo.linear(), world.waypointInBase(task, offset)),
                                               world.initialArmPosture(task), &*world.robot->analyticIk);  // (no deviations here)
  return r.q;
}

// Drives the tool along a straight line to `offset` along the object z axis with a Cartesian
// velocity loop on the true joints (the wrist keeps its angle), for `seconds`; the gripper held
// at `gripper`. Returns the remaining distance (m).
inline double driveTo(physics::PhysicsWorld& physics, model::Task task, double offset, double gripper, double seconds) {
  const model::World& world = physics.world();
  const core::Vec3 target = world.waypointInBase(task, offset);
  const int ticks = static_cast<int>(seconds * world.spec.rates.controlHz);
  const int steps = static_cast<int>(std::lround(1.0 / world.spec.rates.controlHz / physics.timeStep()));
  double distance = 0.0;
  for (int k = 0; k <= ticks; ++k) {
    const model::JointVector q = physics.state().q;
    const core::Vec3 error = target - model::tipPose(world.arm, q).translation();
    distance = error.norm();
    if (k == ticks) break;
    const Eigen::Matrix3d J = model::tipJacobian(world.arm, q).topLeftCorner<3, 3>();
    const core::Vec3 v = error.norm() > 0.05 ? core::Vec3(error.normalized() * 0.05) : core::Vec3(error);
    model::Commands c = hold(world, gripper);
    c.jointVelocity.head<3>() = J.colPivHouseholderQr().solve(2.0 * v);
    physics.setCommands(c);
    physics.step(steps);
  }
  physics.setCommands(hold(world, gripper));
  return distance;
}

}  // namespace panelsim::test
