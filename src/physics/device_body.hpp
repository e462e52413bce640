#pragma once
// A device on the panel (valve, hot-stab connector) as a Bullet rigid body built from its mesh:
// uniform density, principal frame at the centre of mass, convex pieces (collision_shapes.hpp).
// In the water (hydrodynamics.hpp) it displaces its mesh's volume (solid metal: buoyant at its
// centre of mass), takes the drag of the box around its mesh, and carries its added mass
// (physics.added_mass_coefficient · ρ · volume) in its Bullet mass.
#include <memory>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "model/world_spec.hpp"
#include "physics/collision_shapes.hpp"
#include "physics/hydrodynamics.hpp"

namespace panelsim::physics {

class DeviceBody {
 public:
  // `mesh` is in the object frame o; the body starts with its object frame at wMo. `axisInertia`
  // (kg·m²) is added about the object z axis: parts that turn with the device but are not in its
  // mesh. `margin` is its shapes' collision margin.
  DeviceBody(const model::TriangleMesh& mesh, double mass, const core::Pose& wMo, const model::PhysicsSpec& physics, double waterDensity,
             ShapeStore& shapes, double axisInertia = 0.0, double margin = -1.0);

  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }
  const core::Pose& cMo() const { return cMo_; }  // object frame in the body's com frame
  core::Pose wMo() const;
  const HydroBody& hydro() const { return hydro_; }
  // The water's loads (weight and buoyancy, damping, the accelerating current's force), applied
  // as central force and torque. `extraForce` / `extraTorque` (world, at the object origin) are
  // added: external loads.
  void applyLoads(const Flow& flow, double gravity, const core::Vec3& extraForce, const core::Vec3& extraTorque);

 private:
  std::unique_ptr<btRigidBody> body_;
  core::Pose cMo_;
  HydroBody hydro_;  // in the body's com frame
};

}  // namespace panelsim::physics
