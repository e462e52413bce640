#pragma once
// A TrueState made from kinematics alone, without physics: the arm at joints q, the vehicle at
// wMa, everything at rest. For tests, and for rendering a world before a simulation runs.
#include "model/true_state.hpp"
#include "model/world.hpp"

namespace panelsim::sensing {

model::TrueState kinematicState(const model::World& world, const model::JointVector& q, double jaw,
                                const core::Pose& wMa, double time = 0.0);
// The same at the vehicle's rest pose.
model::TrueState kinematicState(const model::World& world, const model::JointVector& q, double jaw);

}  // namespace panelsim::sensing
