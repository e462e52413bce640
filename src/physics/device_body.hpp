#pragma once
// A device on the panel (valve, hot-stab connector) as a Bullet rigid body built from its mesh:
// uniform density, principal frame at the centre of mass, convex pieces (collision_shapes.hpp).
// Devices are solid metal: their buoyancy is the water their mesh displaces.
#include <memory>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "model/world_spec.hpp"
#include "physics/collision_shapes.hpp"

namespace panelsim::physics {

class DeviceBody {
 public:
  // `mesh` is in the object frame o; the body starts with its object frame at wMo. `axisInertia`
  // (kg·m²) is added about the object z axis: parts that turn with the device but are not in its mesh.
  DeviceBody(const model::TriangleMesh& mesh, double mass, const core::Pose& wMo, const model::PhysicsSpec& physics,
             ShapeStore& shapes, double axisInertia = 0.0);

  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }
  const core::Pose& cMo() const { return cMo_; }  // object frame in the body's com frame
  core::Pose wMo() const;
  // Net weight (weight minus buoyancy) and current drag, applied as central force and torque.
  // `extraForce` / `extraTorque` (world, at the object origin) are added: external loads.
  void applyLoads(const core::Vec3& water, double waterDensity, const model::PhysicsSpec& physics, const core::Vec3& extraForce,
                  const core::Vec3& extraTorque);

 private:
  std::unique_ptr<btRigidBody> body_;
  core::Pose cMo_;
  double mass_ = 0.0, volume_ = 0.0;
  core::Vec3 halfExtents_, dragCentre_;  // body frame
};

}  // namespace panelsim::physics
