#pragma once
// The vehicle and the arm as one Bullet btMultiBody: the base is the vehicle (fixed in the tank,
// or floating on its dock), the links are the arm's moving URDF links. Built from the constant
// ArmModel (masses, inertias, joint origins, axes and limits of the URDF):
//   - a URDF link on a fixed joint is merged into the body it hangs from (its mass, inertia and
//     shapes); links fixed to the vehicle belong to the base (their mass is the vehicle's);
//   - each arm joint is driven by a velocity motor whose impulse is bounded by arm.torque_limit,
//     and held within its URDF limits by a limit constraint (in the world only when the joint is
//     near a limit: rows cost time); the jaw opening likewise, with
//     arm.jaw_torque_limit; a mimic joint follows its source through a gear constraint;
//   - the motor torque of each joint is what the joint's current sensor measures.
// Base mass = vehicle mass + added mass (isotropic, linear axes); its inertia the vehicle's. Each
// link's Bullet mass likewise carries its added mass (hydrodynamics.hpp), spread like its own.
//
// Collisions: the hull is the base's collider; every URDF link with collision geometry has a
// collider of its own on the body that carries it (so a link fixed to the vehicle, part0, is not
// the hull: the hull may touch part1, part0 may not). They touch the scene by the kind table of
// collision_filter.hpp, and each other and the hull by the arm's pair table, which is built here:
// model::selfCollisionCandidates less the pairs whose Bullet shapes touch at every one of
// model::allowedCollisionSamples(), and every moving link with the hull.
#include <limits>
#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "model/collision_pairs.hpp"
#include "model/world.hpp"
#include "physics/collision_filter.hpp"
#include "physics/collision_shapes.hpp"
#include "physics/hydrodynamics.hpp"

namespace panelsim::physics {

class VehicleArm {
 public:
  // Registers its colliders with `filter` and allows the arm's pairs there.
  VehicleArm(const model::World& world, btMultiBodyDynamicsWorld& dynamics, ShapeStore& shapes, CollisionFilter& filter, double dt);
  ~VehicleArm();
  VehicleArm(const VehicleArm&) = delete;
  VehicleArm& operator=(const VehicleArm&) = delete;

  // Teleports the vehicle to wMa and the arm to (q, jaw), at rest. For initialisation only.
  void place(const core::Pose& wMa, const model::JointVector& q, double jaw);
  // A fixed base moved kinematically (displacement perturbation of a fixed vehicle).
  void moveFixedBase(const core::Pose& wMa);

  // Motor targets for the next step: arm joint velocities (capped at each joint's URDF velocity
  // limit) and the jaw opening the gripper servoes to. `enabled` false makes every motor limp.
  void setTargets(const model::JointVector& qdot, double jawTarget);
  void setMotorsEnabled(bool enabled);
  // Before each step: the jaw servo, the water's loads on the links (hydrodynamics.hpp: weight and
  // buoyancy, damping, the accelerating current's force) and `baseLoad` (at the vehicle origin) on
  // a floating base.
  void applyLoads(const Flow& flow, const Wrench& baseLoad);
  // After each step: link poses and velocities.
  void update();

  // The state after the last update.
  core::Pose wMa() const;
  core::Vec3 vehicleVelocity() const;  // at the vehicle origin, world
  core::Vec3 vehicleAngularVelocity() const;
  core::Vec3 bodyOmega(int body) const;  // angular velocity of a body (−1: the base), world
  model::JointVector q() const, qdot() const, torque() const;
  double jaw() const, jawVelocity() const, jawTorque() const;
  double jawTarget() const { return jawTarget_; }  // the opening the gripper servoes to
  // A held object stops the jaws where they gripped it (the grip replaces their contacts with it):
  // the servo goes no further closed than `opening`. Cleared by clearJawStop().
  void setJawStop(double opening) { jawStop_ = opening; }
  void clearJawStop() { jawStop_ = -std::numeric_limits<double>::infinity(); }
  core::Pose wMl(int urdfLink) const;  // every URDF link
  // Net weight of the arm in water (N, pulling down: weights less buoyancies) and where one force
  // has its moment, in the vehicle frame, at the current posture: what the vehicle's trim carries.
  double armNetWeight() const;
  core::Vec3 armNetWeightCentre() const;
  double mechanicalEnergy() const;  // kinetic energy of base and links + potential of net weights

  btMultiBody* multiBody() { return body_.get(); }
  // The multibody link of a URDF link's body (−1: the base), and the body frame M link frame.
  int bodyOf(int urdfLink) const { return bodyOfLink_[urdfLink]; }
  const core::Pose& bodyMlink(int urdfLink) const { return bodyMlink_[urdfLink]; }
  int palmBody() const;  // the body carrying the jaws' hinges
  int jawBody(int which) const { return jawBodies_[which]; }  // the gripper link, then its mimic
  // The collider Bullet moves with a body (−1: the hull), or null; and a URDF link's own collider
  // (null for a link without geometry).
  const btCollisionObject* collider(int body) const;
  btCollisionObject* collider(int body);
  const btCollisionObject* linkCollider(int urdfLink) const { return linkColliders_[urdfLink].get(); }
  // The colliders that are the vehicle's: the hull and the links fixed to it.
  std::vector<const btCollisionObject*> vehicleColliders() const;
  bool fixedBase() const { return body_->hasFixedBase(); }

 private:
  core::Pose bodyPose(int body) const;  // world pose of a body's Bullet frame (its com frame)
  void refresh();                       // link poses and velocities from the joint state
  void updateLimits();                  // puts in the world the limit constraints of joints near a limit
  void moveExtraColliders();            // the link colliders Bullet does not move, to their bodies
  // The self pairs whose shapes touch at every sampled configuration (meshes overlapping by construction).
  bool alwaysTouching(btMultiBodyLinkCollider& a, btMultiBodyLinkCollider& b, const std::vector<model::ArmSample>& samples);

  const model::World& world_;
  btMultiBodyDynamicsWorld& dynamics_;
  double dt_;
  std::unique_ptr<btMultiBody> body_;
  std::unique_ptr<btMultiBodyLinkCollider> hull_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> linkColliders_;  // per URDF link (null without geometry)
  std::vector<btMultiBodyLinkCollider*> bodyColliders_;   // per multibody link: the one Bullet moves (may be null)
  std::vector<btMultiBodyLinkCollider*> extraColliders_;  // the others, moved by moveExtraColliders()
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;  // owned: motors, limits, gears
  struct Limit {
    std::unique_ptr<btMultiBodyJointLimitConstraint> constraint;
    int link;
    double lower, upper;
    bool active;
  };
  std::vector<Limit> limits_;
  std::vector<btMultiBodyJointMotor*> armMotors_;
  btMultiBodyJointMotor* jawMotor_ = nullptr;
  std::vector<int> armBodies_;      // multibody link of each arm joint
  std::vector<int> jawBodies_;      // the gripper joint's link, then its mimics
  std::vector<int> bodyOfLink_;     // per URDF link
  std::vector<core::Pose> bodyMlink_;
  std::vector<HydroBody> hydro_;              // per multibody link, in its Bullet (com) frame
  std::vector<core::Pose> linkPose_;          // world pose of each multibody link's com frame
  std::vector<core::Vec3> linkVelocity_;      // of its com, world
  std::vector<core::Vec3> linkOmega_;
  btAlignedObjectArray<btQuaternion> scratchRotations_;
  btAlignedObjectArray<btVector3> scratchOrigins_;
  core::Pose baseMa_ = core::Pose::Identity();  // vehicle frame in the base's com frame
  double jawTarget_ = 0.0;
  double jawStop_ = -std::numeric_limits<double>::infinity();
  bool stepped_ = false;
};

}  // namespace panelsim::physics
