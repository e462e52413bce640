#pragma once
// What moves the end-effector toward a point, tick by tick: the robot's Cartesian servo
// (CartesianController) unless a trial is given a user's own (trial::InterventionOptions::servo,
// examples/own_controller). It is part of the robot, so it works on the robot's belief alone: the
// joints its control stack estimates from the measurements, and its own model of the arm.
#include "core/frames.hpp"
#include "model/arm_model.hpp"

namespace panelsim::control {

class ArmServo {
 public:
  virtual ~ArmServo() = default;
  // One control tick: the joint velocities (rad/s, one per arm joint) that move the end-effector,
  // from the believed joints q, toward `target` (arm base frame), holding the last joint (the
  // wrist roll) at `wristRoll` (rad). Called from the trial's robot thread, one call at a time.
  virtual model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3& target, double wristRoll) const = 0;
};

}  // namespace panelsim::control
