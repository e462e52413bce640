#pragma once
// The water's loads on a rigid body, and the dock's on the vehicle, as plain functions of poses
// and velocities (no Bullet), so they can be checked by hand. One model for the vehicle, the arm's
// links and the panel's devices.
//
// Fossen's equations of motion in a uniform, irrotational current (Fossen 2011, Handbook of Marine
// Craft Hydrodynamics and Motion Control, §7.5 and §10.3), with ν_r = ν − ν_c the body's velocity
// relative to the water (the current has no rotation, so ω_r = ω):
//   M_RB ν̇ + C_RB(ν)ν + M_A ν̇_r + C_A(ν_r)ν_r + D(ν_r)ν_r + g(η) = τ + ρ∇ u̇_c
//   - added mass M_A: isotropic on the linear axes (UWSim's Girona 500 has 49 kg on each and
//     none on the rotations). For such an M_A, M_A ν̇_r + C_A(ν_r)ν_r = a (v̇ − u̇_c) in the world
//     frame exactly, so Bullet carries a·v̇ in the body's mass (mass + a) and this model adds the
//     force a·u̇_c;
//   - Froude–Krylov: ρ∇ u̇_c, the pressure gradient that accelerates the water, on the displaced
//     volume ∇; with the added mass's share, (ρ∇ + a) u̇_c, at the centre of buoyancy. A neutrally
//     buoyant body moving with an accelerating current so keeps moving with it;
//   - damping D(ν_r) = D_L + D_Q |ν_r|, diagonal in the body axes, on the velocity relative to the
//     water at the centre of pressure; its moment about the origin from that lever. One term: no
//     second drag on top;
//   - restoring g(η): the weight at the centre of mass, the buoyancy ρ∇g at the centre of buoyancy.
// Each body's numbers and their sources are where its HydroBody is made (VehicleArm, DeviceBody)
// and in worlds/README.md.
//
// The dock is a 6-DOF spring–damper between the vehicle frame and its anchor (the rest pose, moved
// by a displacement perturbation): F = −k_l (p − p_0) − c_l ṗ, τ = −k_a θ − c_a ω, with θ the
// rotation vector from anchor to vehicle.
#include <Eigen/Core>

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

// A body's hydrostatic and hydrodynamic numbers, in its own frame b (whose origin the wrenches are
// about).
struct HydroBody {
  double mass = 0.0;                      // kg, the rigid body's
  double addedMass = 0.0;                 // kg, each linear axis
  double volume = 0.0;                    // m³ of water displaced
  core::Vec3 centreOfMass = core::Vec3::Zero();
  core::Vec3 centreOfBuoyancy = core::Vec3::Zero();
  core::Vec3 centreOfPressure = core::Vec3::Zero();  // where the damping acts
  Eigen::Matrix<double, 6, 1> linearDamping = Eigen::Matrix<double, 6, 1>::Zero();     // D_L: N·s/m ×3, N·m·s/rad ×3
  Eigen::Matrix<double, 6, 1> quadraticDamping = Eigen::Matrix<double, 6, 1>::Zero();  // D_Q: N·s²/m² ×3, N·m·s²/rad² ×3
};

// The water at the body: uniform velocity and acceleration (world), density.
struct Flow {
  core::Vec3 velocity = core::Vec3::Zero();      // m/s
  core::Vec3 acceleration = core::Vec3::Zero();  // m/s²
  double density = 1025.0;                       // kg/m³
};

// Damping and the accelerating current's force on a body at pose wMb moving with (v, ω) (world; v
// at the body's origin).
Wrench hydrodynamicWrench(const HydroBody& body, const core::Pose& wMb, const core::Vec3& v, const core::Vec3& omega, const Flow& flow);

// Weight and buoyancy, about the body's origin (gravity along −z of the world).
Wrench restoringWrench(const HydroBody& body, const core::Pose& wMb, double waterDensity, double gravity);

// The quadratic damping of a bluff body from a box of half-extents h (its body axes) and a drag
// coefficient: D_Q,i = ½ ρ C_d A_i with A_i the box's face across axis i.
Eigen::Matrix<double, 6, 1> boxQuadraticDamping(const core::Vec3& halfExtents, double dragCoefficient, double waterDensity);

// The Girona 500 from the world's VehicleSpec (frame a, origin the vehicle origin), neutrally
// buoyant: it displaces its own mass of water.
HydroBody vehicleHydroBody(const model::VehicleSpec& vehicle, double waterDensity);

// The dock's spring–damper at the vehicle origin.
Wrench dockWrench(const model::DockSpec& dock, const core::Pose& wMa, const core::Pose& wManchor, const core::Vec3& v,
                  const core::Vec3& omega);

}  // namespace panelsim::physics
