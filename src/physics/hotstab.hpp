#pragma once
// The hot-stab connector and its socket.
//
// In the socket the connector runs on a prismatic joint along the socket axis (the object z
// axis): position s = 0 seated (the collar on the socket face, an end stop), s < 0 pulled out,
// inserted depth = insertion_length + s. Along the joint a velocity motor bounded by the
// friction force holds it still (implicit Coulomb friction, like the valve's): the insertion
// friction everywhere, plus the detent force over the last detent_travel before the seat. So a
// seated connector stays in under gravity and current, comes out only when pulled along the axis
// harder than detent + friction, and seats only when pushed past the detent.
//
// When the probe leaves the bore (depth < 0) the joint is removed and the connector is a free
// body (held by the jaws, or falling). It re-enters when its probe tip is at the mouth, moving
// inward, within capture_radius of the axis and capture_angle of its direction (the chamfered
// mouth); the joint then pulls it onto the axis. While it runs in the socket its contacts with
// the socket and the panel are off (the joint stands for the bore); when free they are on, so a
// misaligned probe stops against the socket face.
#include <memory>

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "physics/device_body.hpp"

namespace panelsim::physics {

class HotStab {
 public:
  HotStab(const model::HotStabSpec& spec, const core::Pose& wMp, const model::TriangleMesh& connectorMesh,
          const model::TriangleMesh& socketMesh, const model::PhysicsSpec& physics, btDiscreteDynamicsWorld& dynamics,
          ShapeStore& shapes);
  ~HotStab();
  HotStab(const HotStab&) = delete;
  HotStab& operator=(const HotStab&) = delete;

  // Before each step: the friction bound, net weight, drag and an external force (world, at the
  // connector's object origin; for tests).
  void beforeStep(const core::Vec3& water, double waterDensity, const core::Vec3& externalForce);
  // After each step: leaves or enters the socket.
  void afterStep();

  bool engaged() const { return joint_ != nullptr; }  // on its joint in the socket
  double position() const;  // s: 0 seated, negative out (m), along the socket axis
  double depth() const;     // m of probe in the bore (0 when out)
  bool seated() const;
  core::Pose wMh() const { return device_.wMo(); }
  const core::Pose& wMs() const { return wMs_; }  // the seated object frame (the socket)
  DeviceBody& device() { return device_; }
  btCollisionObject& socket() { return socket_; }

 private:
  void engage();

  model::HotStabSpec spec_;
  const model::PhysicsSpec& physics_;
  btDiscreteDynamicsWorld& dynamics_;
  DeviceBody device_;
  core::Pose wMs_;
  btCollisionObject socket_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> joint_;
};

}  // namespace panelsim::physics
