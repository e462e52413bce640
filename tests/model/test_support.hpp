#pragma once
// Shared fixtures of the model tests: the project's arm and data folder.
#include <filesystem>

#include "model/arm_model.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }
inline std::filesystem::path arm5eUrdf() { return sourceDir() / "worlds" / "robots" / "arm5e.urdf"; }
inline const model::ArmModel& arm5e() {
  static const model::ArmModel arm = model::loadArmModel(arm5eUrdf(), "kinematic_base", "end_effector");
  return arm;
}
// Uniform random joints within the limits.
template <class Rng>
model::JointVector randomJoints(const model::ArmModel& arm, Rng& rng) {
  model::JointVector q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) q[i] = rng.uniform(arm.armJoint(i).lower, arm.armJoint(i).upper);
  return q;
}

}  // namespace panelsim::test
