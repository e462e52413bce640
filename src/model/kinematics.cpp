#include "model/kinematics.hpp"

namespace panelsim::model {

core::Pose jointTransform(const Joint& joint, double value) {
  core::Pose M = joint.origin;
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous: M.rotate(Eigen::AngleAxisd(value, joint.axis)); break;
    case JointType::Prismatic: M.translate(value * joint.axis); break;
    case JointType::Fixed: break;
  }
  return M;
}

namespace {

// The value of every joint (arm joints from q, the gripper from jaw, mimics from their source).
double jointValue(const ArmModel& model, const JointVector& q, double jaw, int j) {
  const Joint& joint = model.joints[j];
  if (joint.type == JointType::Fixed) return 0.0;
  if (joint.mimicOf >= 0) return joint.mimicMultiplier * jointValue(model, q, jaw, joint.mimicOf) + joint.mimicOffset;
  if (j == model.gripperJoint) return jaw;
  for (int i = 0; i < model.dof(); ++i)
    if (model.armJoints[i] == j) return q[i];
  return 0.0;
}

}  // namespace

void linkPoses(const ArmModel& model, const JointVector& q, double jaw, std::vector<core::Pose>& bMl) {
  // rootMl first, parents before children, then re-expressed in the base frame.
  bMl.resize(model.links.size());
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const int j = model.links[l].parentJoint;
    if (j < 0) {
      bMl[l] = core::Pose::Identity();
      continue;
    }
    const Joint& joint = model.joints[j];
    bMl[l] = bMl[joint.parentLink] * jointTransform(joint, jointValue(model, q, jaw, j));
  }
  const core::Pose baseMroot = bMl[model.baseLink].inverse();
  for (auto& M : bMl) M = baseMroot * M;
}

core::Pose tipPose(const ArmModel& model, const JointVector& q) {
  // Walk the tip's ancestors up to the base, composing from the tip side.
  core::Pose M = core::Pose::Identity();
  int armIndex = model.dof() - 1;
  for (int link = model.tipLink; link != model.baseLink;) {
    const int j = model.links[link].parentJoint;
    const Joint& joint = model.joints[j];
    double value = 0.0;
    if (joint.actuated()) value = q[armIndex--];
    M = jointTransform(joint, value) * M;
    link = joint.parentLink;
  }
  return M;
}

core::Pose linkPose(const ArmModel& model, const JointVector& q, double jaw, int link) {
  std::vector<core::Pose> all;
  linkPoses(model, q, jaw, all);
  return all[link];
}

ChainFrames chainFrames(const ArmModel& model, const JointVector& q) {
  int path[64];
  int depth = 0;
  for (int link = model.tipLink; link != model.baseLink; link = model.joints[model.links[link].parentJoint].parentLink)
    path[depth++] = model.links[link].parentJoint;
  ChainFrames out;
  core::Pose M = core::Pose::Identity();
  int i = 0;
  for (int k = depth - 1; k >= 0; --k) {
    const Joint& joint = model.joints[path[k]];
    if (joint.actuated()) {
      out.frame[i] = M * joint.origin;
      M = M * jointTransform(joint, q[i]);
      ++i;
    } else {
      M = M * jointTransform(joint, 0.0);
    }
  }
  out.tip = M;
  return out;
}

Jacobian tipJacobian(const ArmModel& model, const JointVector& q) {
  const int n = model.dof();
  const ChainFrames F = chainFrames(model, q);
  const core::Vec3 tip = F.tip.translation();
  Jacobian J(6, n);
  for (int k = 0; k < n; ++k) {
    const Joint& joint = model.armJoint(k);
    const core::Vec3 axis = F.frame[k].linear() * joint.axis;
    if (joint.type == JointType::Prismatic) {
      J.col(k) << axis, core::Vec3::Zero();
    } else {
      J.col(k) << axis.cross(tip - F.frame[k].translation()), axis;
    }
  }
  return J;
}

}  // namespace panelsim::model
