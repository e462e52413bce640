#pragma once
// Loads of the water and the dock on the vehicle, and of the current on small bodies, as plain
// functions of poses and velocities (no Bullet), so they can be checked by hand.
//
// Vehicle (Fossen's model, numbers of ../shared/FACTS.md), with v_r = water − vehicle velocity
// at the vehicle origin, per axis of the vehicle frame:
//   current drag      F_i = ½ ρ C_d A_i |v_r,i| v_r,i
//   damping           F_i = D_q,lin |v_r,i| v_r,i,   τ_i = −(D_l,rot + D_q,rot |ω_i|) ω_i
// both acting at the vehicle origin (the centre of the hull). The dock is a 6-DOF spring–damper
// between the vehicle frame and its anchor (the rest pose, moved by a displacement perturbation):
//   F = −k_l (p − p_0) − c_l ṗ,   τ = −k_a θ − c_a ω,  with θ the rotation vector from anchor to vehicle.
#include "core/frames.hpp"
#include "model/world_spec.hpp"

namespace panelsim::physics {

struct Wrench {
  core::Vec3 force = core::Vec3::Zero();   // N, world frame
  core::Vec3 torque = core::Vec3::Zero();  // N·m, world frame, about the point the load acts at
  Wrench& operator+=(const Wrench& o) {
    force += o.force;
    torque += o.torque;
    return *this;
  }
};

// Drag and damping on the vehicle at pose wMa moving with (v, ω) (world, at the vehicle origin)
// in water moving at `water` (world).
Wrench vehicleHydrodynamics(const model::VehicleSpec& vehicle, double waterDensity, const core::Pose& wMa,
                            const core::Vec3& v, const core::Vec3& omega, const core::Vec3& water);

// The dock's spring–damper at the vehicle origin.
Wrench dockWrench(const model::DockSpec& dock, const core::Pose& wMa, const core::Pose& wManchor, const core::Vec3& v,
                  const core::Vec3& omega);

// Current drag on a small body (arm link, device): ½ ρ C_d A |v_r| v_r, with A the area its
// bounding box (half-extents `halfExtents` in the body frame with rotation wRb) shows the flow.
core::Vec3 bodyDrag(double dragCoefficient, double waterDensity, const core::Mat3& wRb, const core::Vec3& halfExtents,
                    const core::Vec3& relativeWater);

}  // namespace panelsim::physics
