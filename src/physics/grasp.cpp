#include "physics/grasp.hpp"

#include "physics/bullet_convert.hpp"

namespace panelsim::physics {

namespace {
constexpr double kTouchDistance = 1e-3;  // m: a contact point this close counts as touching
// rad the jaw target must lie below the opening for a closing command: more than the ~0.01 rad a
// turning T-bar pushes the valve-opened jaws apart, so turning through contacts makes no grasp.
constexpr double kClosing = 0.05;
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
  if (constraint_) {
    // The grip lasts while the jaws squeeze: commanded open, they let go.
    if (arm_.jawTarget() > jaw + kOpening) release();
    return;
  }
  // Closing force: the gripper is commanded closed from where it is, and its motor presses.
  if (arm_.jawBody(0) < 0 || arm_.jawTarget() > jaw - kClosing || arm_.jawTorque() > -physics_.graspMinTorque) return;
  const btCollisionObject* jaw1 = arm_.collider(arm_.jawBody(0));
  const btCollisionObject* jaw2 = arm_.collider(arm_.jawBody(1));
  for (const Object& object : objects_) {
    if (jawTouches(jaw1, object) && jawTouches(jaw2, object)) {
      hold(object);
      return;
    }
  }
}

void Grasp::hold(const Object& object) {
  btMultiBody* mb = arm_.multiBody();
  const int palm = arm_.palmBody();
  const btTransform wMpalm = palm < 0 ? mb->getBaseWorldTransform() : mb->getLink(palm).m_cachedWorldTransform;
  const btTransform wMobject = object.device->body().getCenterOfMassTransform();
  // Pivot at the object's centre of mass; frames that coincide now.
  const btVector3 pivotInPalm = wMpalm.inverse() * wMobject.getOrigin();
  const btMatrix3x3 frameInPalm = wMpalm.getBasis().transpose() * wMobject.getBasis();
  constraint_ = std::make_unique<btMultiBodyFixedConstraint>(mb, palm, &object.device->body(), pivotInPalm, btVector3(0, 0, 0),
                                                             frameInPalm, btMatrix3x3::getIdentity());
  constraint_->setMaxAppliedImpulse(physics_.graspMaxForce * dt_);
  dynamics_.addMultiBodyConstraint(constraint_.get());
  held_ = object.target;
}

void Grasp::release() {
  if (!constraint_) return;
  dynamics_.removeMultiBodyConstraint(constraint_.get());
  constraint_.reset();
  held_ = model::GraspTarget::None;
}

}  // namespace panelsim::physics
