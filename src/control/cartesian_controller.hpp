#pragma once
// Position-only resolved-rate servo of the end-effector toward a waypoint in the arm base frame
// (UJI's Cartesian position loop, ../shared/FACTS.md): v = gain · (p* − p), q̇ from the damped
// pseudo-inverse of the position Jacobian. With 4 DOF only the position is servoed; the wrist
// roll is held at a commanded angle as a fourth task row (otherwise the preferred posture's
// wrist value would spin the gripper); any further redundancy goes to the preferred posture
// through the null space. Works on the robot's belief of its joints, never on the truth.
#include "control/arm_servo.hpp"
#include "model/arm_model.hpp"
#include "model/world_spec.hpp"

namespace panelsim::control {

// The servo's tuning, from the robot's controller.* keys (their defaults live in ControllerSpec).
struct CartesianGains {
  double gain;              // 1/s on the translation error
  double tolerance;         // m: the waypoint counts as reached within it
  double damping;           // m: damping of the pseudo-inverse near singularities
  double maxJointVelocity;  // rad/s, every joint (the largest is scaled down to it)
  double nullSpaceGain;     // 1/s toward the preferred posture
  double limitMargin;       // rad: no motion further into a limit closer than this
  static CartesianGains of(const model::ControllerSpec& c) {
    return {c.cartesianGain, c.waypointTolerance, c.damping, c.maxJointVelocity, c.nullSpaceGain, c.limitMargin};
  }
};

struct CartesianStep {
  model::JointVector qdot;      // the joint velocities to command
  double distance = 0.0;        // m from the waypoint, at the believed joints
  bool reached = false;         // distance within tolerance
};

class CartesianController : public ArmServo {
 public:
  CartesianController(const model::ArmModel& arm, CartesianGains gains, model::JointVector preferred);

  // One control tick: from the believed joints q, toward `target` (base frame), holding the
  // last joint at `wristRoll`.
  CartesianStep step(const model::JointVector& q, const core::Vec3& target, double wristRoll) const;
  // ArmServo: step's joint velocities.
  model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3& target, double wristRoll) const override {
    return step(q, target, wristRoll).qdot;
  }

  const CartesianGains& gains() const { return gains_; }

 private:
  const model::ArmModel& arm_;
  CartesianGains gains_;
  model::JointVector preferred_;
};

}  // namespace panelsim::control
