#pragma once
// The scripted base perturbation of the world file (the paper's vehicle moved by hand in the tank):
// sinusoids on the six base axes plus a time table, linearly interpolated and held after its last
// row. What the six values mean depends on the kind: a wrench on the vehicle (N, N·m, in the
// vehicle frame, at its origin) or a displacement of the dock's anchor (m, rad: x y z then roll
// pitch yaw, in the vehicle's rest frame).
#include <Eigen/Core>

#include "core/frames.hpp"
#include "model/world_spec.hpp"

namespace panelsim::physics {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// The six values at time t (s).
Vector6 perturbationAt(const model::PerturbationSpec& spec, double t);

// A displacement as a pose: translation x y z, rotation from roll pitch yaw.
core::Pose displacementPose(const Vector6& d);

}  // namespace panelsim::physics
