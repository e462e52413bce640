#pragma once
// The truth of a trial as the physics world publishes it after a step: what sensing measures
// and the referee judges. The robot's side (control, mission, planning) never sees it: it gets
// model::Measurements (model/messages.hpp), and tests/layer_rules.cmake forbids it this header.
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/arm_model.hpp"

namespace panelsim::model {

using Twist = Eigen::Matrix<double, 6, 1>;  // linear (m/s) then angular (rad/s), world frame

enum class GraspTarget { None, Valve, HotStab };

struct TrueState {
  double time = 0.0;  // s of simulated time
  core::Pose wMa = core::Pose::Identity();  // vehicle
  Twist vehicleTwist = Twist::Zero();
  core::Vec3 baseDisplacement = core::Vec3::Zero();  // vehicle position minus its rest position (m)
  core::Vec3 currentVelocity = core::Vec3::Zero();   // water velocity at the vehicle (m/s, world)
  JointVector q, qdot, torque;                       // arm joints (rad, rad/s, N·m)
  double jaw = 0.0, jawVelocity = 0.0, jawTorque = 0.0;
  std::vector<core::Pose> wMl;                       // every arm link, indexed like ArmModel::links
  core::Pose wMp = core::Pose::Identity();           // panel
  double valveAngle = 0.0, valveVelocity = 0.0;      // rad from closed
  core::Pose wMh = core::Pose::Identity();           // hot-stab connector (its object frame)
  double connectorDepth = 0.0;                       // m inserted; insertionLength when seated
  bool connectorSeated = true;
  double insertionForce = 0.0;                       // N the socket pushed the connector back out along its axis (joint and
                                                     // contacts), the mean over the last step() call

  GraspTarget grasp = GraspTarget::None;
  // An arm link on the panel, the socket, the hull or another arm link, or a link other than the
  // gripper's on a device; contactDescription names the pair as the planner does ("part3–panel",
  // "part4_jaw1–part2", "part2–vehicle").
  bool armContact = false;
  std::string contactDescription;
  core::Vec3 contactPoint = core::Vec3::Zero();      // where they touch (world), when armContact
  std::string fault;                                 // numerical failure (a NaN, divergence); empty when sound
};

}  // namespace panelsim::model
