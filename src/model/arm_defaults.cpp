#include "model/arm_defaults.hpp"

#include <algorithm>
#include <cmath>

namespace panelsim::model {

namespace {
constexpr double kStandardGravity = 9.80665;  // m/s²: the rule sizes motors in air
}

double holdingTorque(const ArmModel& arm, int armJointIndex) {
  const int joint = arm.armJoints[armJointIndex];
  const bool prismatic = arm.joints[joint].type == JointType::Prismatic;
  double load = 0.0;  // kg·m (kg for a prismatic joint)
  for (const Link& link : arm.links) {
    double reach = link.inertial.com.norm();
    bool moved = false;
    for (int j = link.parentJoint; j >= 0; j = arm.links[arm.joints[j].parentLink].parentJoint) {
      if (j == joint) {
        moved = true;
        break;
      }
      reach += arm.joints[j].origin.translation().norm();
    }
    if (moved) load += link.inertial.mass * (prismatic ? 1.0 : reach);
  }
  return std::max(1.0, 2.0 * kStandardGravity * load);
}

std::vector<double> defaultTorqueLimits(const ArmModel& arm) {
  std::vector<double> limits;
  for (int i = 0; i < arm.dof(); ++i) {
    const double effort = arm.armJoint(i).maxEffort;
    limits.push_back(effort > 0.0 ? effort : holdingTorque(arm, i));
  }
  return limits;
}

std::vector<double> defaultTorqueConstants(const std::vector<double>& torqueLimits) {
  std::vector<double> constants;
  for (double limit : torqueLimits) constants.push_back(limit / kFullScaleCurrent);
  return constants;
}

std::vector<double> defaultPreferredPosture(const ArmModel& arm) {
  std::vector<double> q;
  for (int i = 0; i < arm.dof(); ++i) {
    const Joint& j = arm.armJoint(i);
    if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
      q.push_back(0.5 * (j.lower + j.upper));
    } else {
      q.push_back(std::clamp(0.0, j.lower, j.upper));
    }
  }
  return q;
}

void completeArmDefaults(WorldSpec& spec, const ArmModel& arm) {
  const std::size_t n = arm.dof();
  if (spec.arm.torqueLimit.empty()) spec.arm.torqueLimit = defaultTorqueLimits(arm);
  if (spec.arm.torqueConstant.empty()) spec.arm.torqueConstant = defaultTorqueConstants(spec.arm.torqueLimit);
  if (spec.arm.encoders.offset.empty()) spec.arm.encoders.offset.assign(n, 0.0);
  if (spec.arm.encoders.drift.empty()) spec.arm.encoders.drift.assign(n, 0.0);
  if (spec.controller.preferredPosture.empty()) spec.controller.preferredPosture = defaultPreferredPosture(arm);
}

std::string jointCountSource(const ArmModel& arm) {
  return std::to_string(arm.dof()) + " moving joint" + (arm.dof() == 1 ? "" : "s") + " from '" + arm.links[arm.baseLink].name +
         "' to '" + arm.links[arm.tipLink].name + "' in " + arm.source;
}

}  // namespace panelsim::model
