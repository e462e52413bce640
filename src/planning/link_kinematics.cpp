#include "planning/link_kinematics.hpp"

#include <cmath>

#include "core/error.hpp"
#include "model/kinematics.hpp"

namespace panelsim::planning {

LinkKinematics::LinkKinematics(const model::ArmModel& arm) : dof_(arm.dof()) {
  if (arm.links.size() > static_cast<std::size_t>(kMaxLinks)) {
    throw core::InputError({arm.source, 0}, "", std::to_string(arm.links.size()) + " links; at most " + std::to_string(kMaxLinks) + " are supported");
  }
  // The root's pose in the base frame: above the base every joint is fixed (ArmModel's rule).
  std::vector<core::Pose> atZero;
  model::linkPoses(arm, model::JointVector::Zero(arm.dof()), 0.0, atZero);
  for (std::size_t l = 0; l < arm.links.size(); ++l)
    if (arm.links[l].parentJoint < 0) bMroot_ = atZero[l];

  // Resolves a joint to (source coordinate, multiplier, offset), following mimics.
  const auto resolve = [&](int j, auto&& self) -> Step {
    const model::Joint& joint = arm.joints[j];
    Step s;
    if (joint.type == model::JointType::Fixed) return s;
    if (joint.mimicOf >= 0) {
      Step of = self(joint.mimicOf, self);
      s.source = of.source;
      s.multiplier = joint.mimicMultiplier * of.multiplier;
      s.offset = joint.mimicMultiplier * of.offset + joint.mimicOffset;
      return s;
    }
    if (j == arm.gripperJoint) s.source = dof_;
    for (int i = 0; i < dof_; ++i)
      if (arm.armJoints[i] == j) s.source = i;
    return s;
  };
  for (const auto& link : arm.links) {
    Step s;
    if (link.parentJoint >= 0) {
      const model::Joint& joint = arm.joints[link.parentJoint];
      s = resolve(link.parentJoint, resolve);
      s.parent = joint.parentLink;
      s.R0 = joint.origin.linear();
      s.t0 = joint.origin.translation();
      s.type = s.source >= 0 ? joint.type : model::JointType::Fixed;
      s.axis = joint.axis;
      for (int k = 0; k < 3; ++k)
        if (std::abs(std::abs(joint.axis[k]) - 1.0) < 1e-12) s.principal = k;
    }
    steps_.push_back(s);
  }
}

void LinkKinematics::compute(const model::JointVector& q, double jaw, core::Pose* bMl) const {
  for (std::size_t l = 0; l < steps_.size(); ++l) {
    const Step& s = steps_[l];
    if (s.parent < 0) {
      bMl[l] = bMroot_;
      continue;
    }
    const double value = s.source < 0 ? 0.0 : s.multiplier * (s.source < dof_ ? q[s.source] : jaw) + s.offset;
    core::Mat3 R = s.R0;
    core::Vec3 t = s.t0;
    switch (s.type) {
      case model::JointType::Revolute:
      case model::JointType::Continuous: {
        const double c = std::cos(value), sn = std::sin(value);
        if (s.principal >= 0) {
          // About a principal axis k (sign folded into the angle): two columns mix, one stays.
          const int i = (s.principal + 1) % 3, j = (s.principal + 2) % 3;
          const double sk = s.axis[s.principal] > 0 ? sn : -sn;
          R.col(i) = s.R0.col(i) * c + s.R0.col(j) * sk;
          R.col(j) = s.R0.col(j) * c - s.R0.col(i) * sk;
        } else {
          // Rodrigues' formula.
          const core::Vec3& a = s.axis;
          core::Mat3 K;
          K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
          R = s.R0 * (core::Mat3::Identity() * c + sn * K + (1.0 - c) * a * a.transpose());
        }
        break;
      }
      case model::JointType::Prismatic: t += s.R0 * (value * s.axis); break;
      case model::JointType::Fixed: break;
    }
    const core::Pose& P = bMl[s.parent];
    bMl[l].linear() = P.linear() * R;
    bMl[l].translation() = P.linear() * t + P.translation();
    bMl[l].makeAffine();
  }
}

}  // namespace panelsim::planning
