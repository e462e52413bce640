#pragma once
// The valve: its handle on a revolute joint about the object z axis (the stem), between end stops
// at 0 (closed) and `range` (open). Friction is a velocity motor that holds the joint still with
// at most breakaway + viscous·|ω| of torque: below breakaway it does not move; above, it turns
// against breakaway plus viscous friction. Being a bounded velocity constraint it is implicit
// (stable with the handle's tiny inertia). Nothing ever sets its angle: it turns only when a
// torque reaches it, from jaw contacts or a grasp. At an end stop the stop's constraint takes
// whatever torque arrives, so the wrist that pushes it stalls and its torque rises.
#include <memory>

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "physics/device_body.hpp"

namespace panelsim::physics {

class Valve {
 public:
  Valve(const model::ValveSpec& spec, const core::Pose& wMp, const model::TriangleMesh& mesh, const model::PhysicsSpec& physics,
        double waterDensity, btDiscreteDynamicsWorld& dynamics, ShapeStore& shapes);
  ~Valve();
  Valve(const Valve&) = delete;
  Valve& operator=(const Valve&) = delete;

  // Before each step: the friction bound for this step, net weight, drag and an external torque
  // about the stem (N·m, positive opening; for tests of the friction itself).
  void beforeStep(const Flow& flow, double externalTorque);
  double angle() const;     // rad from closed
  double velocity() const;  // rad/s, positive opening
  core::Pose wMo() const { return device_.wMo(); }
  DeviceBody& device() { return device_; }

 private:
  model::ValveSpec spec_;
  const model::PhysicsSpec& physics_;
  btDiscreteDynamicsWorld& dynamics_;
  DeviceBody device_;
  core::Pose wMclosed_;  // the object frame when closed
  std::unique_ptr<btGeneric6DofSpring2Constraint> joint_;
};

}  // namespace panelsim::physics
