#pragma once
// The hot-stab connector and its socket (receptacle), by physics.socket:
//
// `contact`: the socket is its mesh, convex pieces of a bell mouth (a 30° lead-in cone
// from Ø 80 mm) and a Ø 34 mm bore for the Ø 30 mm probe, and a free connector enters it by Bullet
// contacts with friction: a probe that lands on the cone slides in or, pushed too far off the axis
// or tilted, wedges and jams as the geometry and the friction say. The socket and the connector
// collide with a margin of kSocketMargin (the bore's 2 mm clearance a side would vanish under the
// world's 1 mm margin on both). With its tip past the socket face the probe is in the seal: a
// joint that constrains nothing but the motion along the axis, which its friction motor resists
// with insertion_friction (the contacts do the guiding). The last detent_travel before the seat is
// the latch: a probe that reaches it, 7 cm into the bore and so within its play of the axis
// (1.6 mm and 2.6°), is taken onto the axis by the full joint below, with the detent.
//
// `capture` (default): a rule for the mouth. A free connector whose probe tip reaches the mouth moving
// inward, within capture_radius of the axis and capture_angle of its direction, is put on the
// joint, which pulls it onto the axis and guides it the whole way in.
//
// The joint: prismatic along the socket axis (the object z axis), position s = 0 seated (the
// collar on the socket face, an end stop), s < 0 pulled out, inserted depth = insertion_length + s.
// Along it a velocity motor bounded by the friction force holds it still (implicit Coulomb
// friction, like the valve's): insertion_friction everywhere, plus detent_force over the last
// detent_travel. So a seated connector stays in under gravity and current, comes out only when
// pulled along the axis harder than detent + friction, and seats only when pushed past the detent.
// While on the joint its contacts with the socket are off (the joint stands for the bore), and
// while in the socket those with the panel (the bore goes on through the board). It leaves the joint at the mouth (capture) or at the latch's end (contact); out of the
// bore the connector is a free body, held by the jaws or falling.
#include <memory>

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "physics/device_body.hpp"

namespace panelsim::physics {

class HotStab {
 public:
  static constexpr double kSocketMargin = 2e-4;  // m

  HotStab(const model::HotStabSpec& spec, const core::Pose& wMp, const model::TriangleMesh& connectorMesh,
          const model::TriangleMesh& socketMesh, const model::PhysicsSpec& physics, double waterDensity,
          btDiscreteDynamicsWorld& dynamics, ShapeStore& shapes);
  ~HotStab();
  HotStab(const HotStab&) = delete;
  HotStab& operator=(const HotStab&) = delete;

  // Before each step: the friction bound, the water's loads and an external force (world, at the
  // connector's object origin; for tests).
  void beforeStep(const Flow& flow, const core::Vec3& externalForce);
  // After each step of dt seconds: measures the socket's push on the connector, then leaves or
  // takes the joint.
  void afterStep(double dt);

  bool engaged() const { return joint_ != nullptr && !sealOnly_; }  // on its joint, which stands for the bore
  bool inSocket() const { return joint_ != nullptr; }                // on it or in the seal
  double position() const;  // s: 0 seated, negative out (m), along the socket axis
  double depth() const;     // m of probe past the socket face, in the mouth (0 when out)
  bool seated() const;
  // The socket's push on the connector back out along its axis over the last step (N; negative
  // when it pulled it in): the joint's (friction, detent, the seat's stop) and the bore's contacts'
  // normal and friction forces. What a load cell on the probe would read as insertion resistance.
  double insertionForce() const { return insertionForce_; }
  core::Pose wMh() const { return device_.wMo(); }
  const core::Pose& wMs() const { return wMs_; }  // the seated object frame (the socket)
  DeviceBody& device() { return device_; }
  btCollisionObject& socket() { return socket_; }

 private:
  double measureInsertionForce(double dt) const;
  void engage(bool sealOnly);
  void release();

  model::HotStabSpec spec_;
  const model::PhysicsSpec& physics_;
  btDiscreteDynamicsWorld& dynamics_;
  DeviceBody device_;
  core::Pose wMs_;
  btCollisionObject socket_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> joint_;
  btJointFeedback jointFeedback_;
  double insertionForce_ = 0.0;
  bool sealOnly_ = false;  // contact: the joint is the seal's friction alone
};

}  // namespace panelsim::physics
