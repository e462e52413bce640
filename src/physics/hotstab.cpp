#include "physics/hotstab.hpp"

#include <algorithm>
#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/collision_filter.hpp"

namespace panelsim::physics {

namespace {
constexpr int kAxis = 2;                 // the 6-DOF constraint's translation along z
constexpr double kSeatTolerance = 2e-3;  // m: within this of the stop it counts as seated (home)
constexpr double kMouthWindow = 0.01;    // m before the mouth where the probe can be captured
constexpr double kLatchSlack = 2e-3;  // m beyond the latch before it lets go (contact)
// A free probe whose axis is this close to the socket's is in the mouth (Ø 80 mm mouth, Ø 30 mm
// probe): its depth counts from the face.
constexpr double kMouthReach = 0.025;  // m
}  // namespace

HotStab::HotStab(const model::HotStabSpec& spec, const core::Pose& wMp, const model::TriangleMesh& connectorMesh,
                 const model::TriangleMesh& socketMesh, const model::PhysicsSpec& physics, double waterDensity,
                 btDiscreteDynamicsWorld& dynamics, ShapeStore& shapes)
    : spec_(spec),
      physics_(physics),
      dynamics_(dynamics),
      device_(connectorMesh, spec.mass, wMp * spec.pMo, physics, waterDensity, shapes, 0.0, kSocketMargin),
      wMs_(wMp * spec.pMo) {
  auto compound = std::make_unique<btCompoundShape>();
  addMeshShapes(socketMesh, core::Pose::Identity(), kSocketMargin, *compound, shapes);
  socket_.setCollisionShape(shapes.add(std::move(compound)));
  socket_.setWorldTransform(toBt(wMs_));
  socket_.setFriction(std::sqrt(physics.contactFriction));
  dynamics_.addCollisionObject(&socket_, collisionGroup(BodyKind::Socket), collisionMask(BodyKind::Socket));
  dynamics_.addRigidBody(&device_.body(), collisionGroup(BodyKind::Connector), collisionMask(BodyKind::Connector));
  engage(false);
}

HotStab::~HotStab() {
  release();
  dynamics_.removeRigidBody(&device_.body());
  dynamics_.removeCollisionObject(&socket_);
}

void HotStab::engage(bool sealOnly) {
  release();
  sealOnly_ = sealOnly;
  // Its linear axes are the socket's (frame A).
  joint_ = std::make_unique<btGeneric6DofSpring2Constraint>(btTypedConstraint::getFixedBody(), device_.body(), toBt(wMs_),
                                                            toBt(device_.cMo()));
  if (sealOnly) {
    // Nothing held (a lower limit above the upper frees an axis): the contacts guide it.
    joint_->setLinearLowerLimit(btVector3(1, 1, 1));
    joint_->setLinearUpperLimit(btVector3(-1, -1, -1));
    joint_->setAngularLowerLimit(btVector3(1, 1, 1));
    joint_->setAngularUpperLimit(btVector3(-1, -1, -1));
  } else {
    // Free along the axis from beyond where it lets go to the seat; everything else locked (keyed probe).
    const double lowest = physics_.socket == model::SocketModel::Contact ? -spec_.detentTravel - 10 * kLatchSlack : -spec_.insertionLength - 0.05;
    joint_->setLinearLowerLimit(btVector3(0, 0, lowest));
    joint_->setLinearUpperLimit(btVector3(0, 0, 0));
    joint_->setAngularLowerLimit(btVector3(0, 0, 0));
    joint_->setAngularUpperLimit(btVector3(0, 0, 0));
  }
  joint_->setJointFeedback(&jointFeedback_);
  joint_->enableFeedback(true);
  joint_->enableMotor(kAxis, true);
  joint_->setTargetVelocity(kAxis, 0.0);
  dynamics_.addConstraint(joint_.get(), true);
}

void HotStab::release() {
  if (!joint_) return;
  dynamics_.removeConstraint(joint_.get());
  joint_.reset();
  sealOnly_ = false;
}

double HotStab::position() const { return (wMs_.inverse() * wMh()).translation().z(); }

double HotStab::depth() const {
  const double s = position();
  if (joint_) return std::max(0.0, spec_.insertionLength + s);
  const double lateral = (wMs_.inverse() * wMh()).translation().head<2>().norm();
  return lateral < kMouthReach ? std::max(0.0, spec_.insertionLength + s) : 0.0;
}

bool HotStab::seated() const { return engaged() && position() > -kSeatTolerance; }

void HotStab::beforeStep(const Flow& flow, const core::Vec3& externalForce) {
  if (joint_) {
    const bool inDetent = !sealOnly_ && position() > -spec_.detentTravel;
    joint_->setMaxMotorForce(kAxis, spec_.insertionFriction + (inDetent ? spec_.detentForce : 0.0));
  }
  device_.applyLoads(flow, physics_.gravity, externalForce, core::Vec3::Zero());
}

double HotStab::measureInsertionForce(double dt) const {
  core::Vec3 onConnector = core::Vec3::Zero();
  if (joint_) onConnector += toEigen(jointFeedback_.m_appliedForceBodyB);
  // Contact impulses act along +n (and the friction directions) on body A, the opposite on B.
  btDispatcher* dispatcher = dynamics_.getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool connectorIsA = manifold->getBody0() == &device_.body() && manifold->getBody1() == &socket_;
    const bool connectorIsB = manifold->getBody1() == &device_.body() && manifold->getBody0() == &socket_;
    if (!connectorIsA && !connectorIsB) continue;
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& pt = manifold->getContactPoint(k);
      const btVector3 impulse = pt.m_normalWorldOnB * pt.getAppliedImpulse() + pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      onConnector += (connectorIsA ? 1.0 : -1.0) * toEigen(impulse) / dt;
    }
  }
  return -onConnector.dot(wMs_.linear().col(2));  // the axis points in, towards the seat
}

void HotStab::afterStep(double dt) {
  insertionForce_ = measureInsertionForce(dt);
  const core::Vec3 axis = wMs_.linear().col(2);
  const double s = position();
  const core::Pose sMh = wMs_.inverse() * wMh();
  const double lateral = sMh.translation().head<2>().norm();
  const double tilt = std::acos(std::clamp(sMh.linear()(2, 2), -1.0, 1.0));
  const bool pastFace = s > -spec_.insertionLength && lateral < kMouthReach;
  if (physics_.socket == model::SocketModel::Contact) {
    if (engaged() && s < -spec_.detentTravel - kLatchSlack) engage(true);  // out of the latch, into the seal
    // Into the latch: a probe that got this deep is in the bore, as aligned as its clearance lets it.
    if (sealOnly_ && s > -spec_.detentTravel) engage(false);
    if (sealOnly_ && !pastFace) release();  // out of the socket
    if (!joint_ && pastFace) engage(true);  // into the seal
    return;
  }
  if (joint_) {
    if (s < -spec_.insertionLength - 0.002) release();  // the probe tip has left the mouth
    return;
  }
  const double inward = toEigen(device_.body().getLinearVelocity()).dot(axis);
  const bool atMouth = s > -spec_.insertionLength - kMouthWindow && s < -spec_.insertionLength + 0.005;
  if (atMouth && inward > 0.0 && lateral < physics_.captureRadius && tilt < physics_.captureAngle) engage(false);
}

}  // namespace panelsim::physics
