#include "physics/grasp.hpp"

#include "physics/bullet_convert.hpp"

#include <cmath>

namespace panelsim::physics {

namespace {
constexpr double kTouchDistance = 1e-3;  // m: a contact point this close counts as touching
constexpr double kClosing = 0.01;  // rad the jaw target must lie below the opening while closing
constexpr double kOpening = 0.01;  // rad the target must lie above the opening to let go
}

Grasp::Grasp(VehicleArm& arm, btMultiBodyDynamicsWorld& dynamics, const model::PhysicsSpec& physics, double dt)
    : arm_(arm), dynamics_(dynamics), physics_(physics), dt_(dt) {}

Grasp::~Grasp() { release(); }

void Grasp::addObject(model::GraspTarget target, DeviceBody& device, const Eigen::AlignedBox3d& zone) {
  objects_.push_back({target, &device, zone});
}

bool Grasp::jawTouches(const btCollisionObject* jaw, const Object& object) const {
  const btCollisionObject* body = &object.device->body();
  const core::Pose oMw = object.device->wMo().inverse();
  btDispatcher* dispatcher = dynamics_.getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool jawFirst = manifold->getBody0() == jaw && manifold->getBody1() == body;
    if (!jawFirst && !(manifold->getBody0() == body && manifold->getBody1() == jaw)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > kTouchDistance) continue;
      const btVector3& onObject = jawFirst ? point.getPositionWorldOnB() : point.getPositionWorldOnA();
      if (object.zone.contains(oMw * toEigen(onObject))) return true;
    }
  }
  return false;
}

void Grasp::update() {
  const double jaw = arm_.jaw();
  // A grip needs a closing command: the gripper told to close further than before. An object that
  // pushes jaws held open further apart (a T-bar turned through contacts, a swaying base) makes
  // the motor press too, but is no grasp.
  const double target = arm_.jawTarget();
  if (target < lastTarget_ - 1e-9) closing_ = true;
  if (target > lastTarget_ + 1e-9) closing_ = false;
  lastTarget_ = target;
  if (constraint_) {
    // The grip lasts while the jaws squeeze: commanded open, they let go.
    if (target > jaw + kOpening) release();
    return;
  }
  // Closing force: the gripper is commanded closed from where it is, and its motor presses.
  if (!closing_ || arm_.jawBody(0) < 0 || target > jaw - kClosing || arm_.jawTorque() > -physics_.graspMinTorque) return;
  const btCollisionObject* jaw1 = arm_.collider(arm_.jawBody(0));
  const btCollisionObject* jaw2 = arm_.collider(arm_.jawBody(1));
  for (const Object& object : objects_) {
    if (jawTouches(jaw1, object) && jawTouches(jaw2, object)) {
      hold(object);
      return;
    }
  }
}

btTransform Grasp::wMpalm() const {
  const int palm = arm_.palmBody();
  return palm < 0 ? arm_.multiBody()->getBaseWorldTransform() : arm_.multiBody()->getLink(palm).m_cachedWorldTransform;
}

void Grasp::setJawContacts(btCollisionObject& object, bool enabled) {
  btOverlappingPairCache* pairs = dynamics_.getBroadphase()->getOverlappingPairCache();
  for (const int body : {arm_.jawBody(0), arm_.jawBody(1)}) {
    btCollisionObject* part = arm_.collider(body);
    if (!part) continue;
    part->setIgnoreCollisionCheck(&object, !enabled);
    object.setIgnoreCollisionCheck(part, !enabled);
    // The pair's contact manifold would otherwise keep its last points, and the solver push them.
    if (!enabled) pairs->removeOverlappingPair(part->getBroadphaseHandle(), object.getBroadphaseHandle(), dynamics_.getDispatcher());
  }
}

void Grasp::hold(const Object& object) {
  btMultiBody* mb = arm_.multiBody();
  const int palm = arm_.palmBody();
  const btTransform wMp = wMpalm();
  const btTransform wMobject = object.device->body().getCenterOfMassTransform();
  // The grip point: between the jaws.
  const btVector3 grip = 0.5 * (arm_.collider(arm_.jawBody(0))->getWorldTransform().getOrigin() +
                                arm_.collider(arm_.jawBody(1))->getWorldTransform().getOrigin());
  constraint_ = std::make_unique<btMultiBodyPoint2Point>(mb, palm, &object.device->body(), wMp.inverse() * grip,
                                                         wMobject.inverse() * grip);
  constraint_->setMaxAppliedImpulse(physics_.graspMaxForce * dt_);
  dynamics_.addMultiBodyConstraint(constraint_.get());
  palmRobject_ = wMp.getBasis().transpose() * wMobject.getBasis();
  heldObject_ = &object;
  held_ = object.target;
  // The grip stands for the jaws' contacts with what they hold: jaws pressing a cylinder between
  // their converging faces would lever it in the grip without end. (The palm still collides with
  // it, so a held object never sinks into the hand.)
  setJawContacts(object.device->body(), false);
  arm_.setJawStop(arm_.jaw());
}

void Grasp::applyGripTorque() {
  if (!constraint_) return;
  btMultiBody* mb = arm_.multiBody();
  const int palm = arm_.palmBody();
  btRigidBody& body = heldObject_->device->body();
  const btMatrix3x3 wRpalm = wMpalm().getBasis();
  // The rotation (world frame) that takes the object from where the grip holds it to where it is.
  const Eigen::AngleAxisd error(toEigen(body.getCenterOfMassTransform().getBasis() * (wRpalm * palmRobject_).transpose()));
  core::Vec3 e = error.angle() * error.axis();
  // Past the grip's friction torque the object turns in the jaws and stays turned: the grip's
  // reference follows, leaving the deflection the friction can hold.
  const double slipAngle = physics_.graspMaxTorque / physics_.graspAngularStiffness;
  if (e.norm() > slipAngle) {
    const core::Vec3 slip = e - e.normalized() * slipAngle;
    const core::Mat3 wRslip = Eigen::AngleAxisd(slip.norm(), slip.normalized()).toRotationMatrix();
    // New reference: the old one turned by the slip (in the world frame), seen from the palm.
    palmRobject_ = wRpalm.transpose() * toBt(core::Mat3(wRslip)) * wRpalm * palmRobject_;
    e = e.normalized() * slipAngle;
  }
  // Implicit in the step: the torque that the spring and damper would exert at the step's end, so
  // the grip is stable whatever the object's inertia (a connector's roll inertia, ~1e-4 kg·m², met
  // with 2 N·m·s/rad explicitly would reverse its spin every millisecond). The palm, on the arm,
  // counts as much the heavier.
  const double k = physics_.graspAngularStiffness, b = k * dt_ + physics_.graspAngularDamping;
  const core::Vec3 omega = toEigen(body.getAngularVelocity()) - arm_.bodyOmega(palm);
  const core::Mat3 invInertia = toEigen(body.getInvInertiaTensorWorld());
  core::Vec3 torque = (core::Mat3::Identity() + b * dt_ * invInertia).lu().solve(core::Vec3(-k * e - b * omega));
  if (torque.norm() > physics_.graspMaxTorque) torque *= physics_.graspMaxTorque / torque.norm();
  body.applyTorque(toBt(torque));
  if (palm < 0) {
    mb->addBaseTorque(toBt(core::Vec3(-torque)));
  } else {
    mb->addLinkTorque(palm, toBt(core::Vec3(-torque)));
  }
}

void Grasp::release() {
  if (!constraint_) return;
  dynamics_.removeMultiBodyConstraint(constraint_.get());
  constraint_.reset();
  setJawContacts(heldObject_->device->body(), true);
  arm_.clearJawStop();
  heldObject_ = nullptr;
  held_ = model::GraspTarget::None;
}

}  // namespace panelsim::physics
