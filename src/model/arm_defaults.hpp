#pragma once
// Defaults sized to the loaded arm (worlds/README.md, "Another arm"): what a world leaves out of
// its per-joint keys comes from the URDF, or from a documented rule where the URDF says nothing.
#include <string>
#include <vector>

#include "model/arm_model.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

// A joint reads this current at its torque limit when the world gives no torque constant
// (the ARM5E wrist's figure: 15 N·m at 2 N·m/A, its end stop at the valve).
constexpr double kFullScaleCurrent = 7.5;  // A

// Where the URDF gives no effort (no <limit>, or effort 0): twice the torque that holds everything
// the joint moves stretched out, in air (each link's mass at the longest distance the chain allows
// its centre of mass from the joint: the sum of the joint origins below it and its own offset),
// and at least 1 N·m (N for a prismatic joint, which holds the weight itself).
double holdingTorque(const ArmModel& arm, int armJointIndex);
// N·m (N) per arm joint: the URDF's effort where it is positive, holdingTorque where not.
std::vector<double> defaultTorqueLimits(const ArmModel& arm);
// N·m/A per arm joint: each torque limit reads kFullScaleCurrent.
std::vector<double> defaultTorqueConstants(const std::vector<double>& torqueLimits);
// The middle of each joint's limits (0 where a limit is missing, moved inside the other one).
std::vector<double> defaultPreferredPosture(const ArmModel& arm);
// Fills the per-joint values `spec` leaves empty (torque limits and constants, encoder offsets
// and drifts, the preferred posture) for `arm`. Task postures have no default for another arm.
void completeArmDefaults(WorldSpec& spec, const ArmModel& arm);
// For messages, where the joint count comes from: "6 moving joints from 'mount' to 'tool0' in
// worlds/robots/arm6.urdf".
std::string jointCountSource(const ArmModel& arm);

}  // namespace panelsim::model
