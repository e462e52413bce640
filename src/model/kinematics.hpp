#pragma once
// Direct kinematics and the geometric Jacobian as free functions over (model, q): the model is
// constant, the joint values are the state (Pinocchio's algorithm(model, data, q) split).
// All poses are in the arm base frame b.
#include <vector>

#include "model/arm_model.hpp"

namespace panelsim::model {

// parent link M child link for one joint at position `value` (radians or metres).
core::Pose jointTransform(const Joint& joint, double value);

// bMl for every link (indexed like model.links), for arm joints q and gripper opening `jaw`.
// Links above the base (the vehicle side) get their pose relative to the base too.
void linkPoses(const ArmModel& model, const JointVector& q, double jaw, std::vector<core::Pose>& bMl);

// bMe: the tip link's pose. Only the joints on the chain are evaluated.
core::Pose tipPose(const ArmModel& model, const JointVector& q);

// bMl of one link (jaw links included).
core::Pose linkPose(const ArmModel& model, const JointVector& q, double jaw, int link);

// The frames of the chain at q: frame[i] is arm joint i's frame before its own motion (its axis
// is frame[i].linear() * joint.axis), tip is bMe.
struct ChainFrames {
  core::Pose frame[kMaxDof];
  core::Pose tip;
};
ChainFrames chainFrames(const ArmModel& model, const JointVector& q);

// The geometric Jacobian of the tip origin in the base frame: rows 0-2 map q̇ to the linear
// velocity of the tip origin, rows 3-5 to the angular velocity.
Jacobian tipJacobian(const ArmModel& model, const JointVector& q);

}  // namespace panelsim::model
