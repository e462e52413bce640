#include "physics/hotstab.hpp"

#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/vehicle_arm.hpp"

namespace panelsim::physics {

namespace {
constexpr int kAxis = 2;                 // the 6-DOF constraint's translation along z
constexpr double kSeatTolerance = 2e-3;  // m: within this of the stop it counts as seated (home)
constexpr double kMouthWindow = 0.01;    // m before the mouth where the probe can be captured
}  // namespace

HotStab::HotStab(const model::HotStabSpec& spec, const core::Pose& wMp, const model::TriangleMesh& connectorMesh,
                 const model::TriangleMesh& socketMesh, const model::PhysicsSpec& physics, btDiscreteDynamicsWorld& dynamics,
                 ShapeStore& shapes)
    : spec_(spec), physics_(physics), dynamics_(dynamics), device_(connectorMesh, spec.mass, wMp * spec.pMo, physics, shapes),
      wMs_(wMp * spec.pMo) {
  auto compound = std::make_unique<btCompoundShape>();
  addMeshShapes(socketMesh, core::Pose::Identity(), physics.collisionMargin, *compound, shapes);
  socket_.setCollisionShape(shapes.add(std::move(compound)));
  socket_.setWorldTransform(toBt(wMs_));
  socket_.setFriction(std::sqrt(physics.contactFriction));
  dynamics_.addCollisionObject(&socket_, kSocketGroup, kArmGroup | kConnectorGroup);
  dynamics_.addRigidBody(&device_.body(), kConnectorGroup, kArmGroup | kPanelGroup | kValveGroup | kSocketGroup);
  engage();
}

HotStab::~HotStab() {
  if (joint_) dynamics_.removeConstraint(joint_.get());
  dynamics_.removeRigidBody(&device_.body());
  dynamics_.removeCollisionObject(&socket_);
}

void HotStab::engage() {
  joint_ = std::make_unique<btGeneric6DofSpring2Constraint>(btTypedConstraint::getFixedBody(), device_.body(), toBt(wMs_),
                                                            toBt(device_.cMo()));
  // Free along the axis from beyond the mouth to the seat; everything else locked (keyed probe).
  joint_->setLinearLowerLimit(btVector3(0, 0, -spec_.insertionLength - 0.05));
  joint_->setLinearUpperLimit(btVector3(0, 0, 0));
  joint_->setAngularLowerLimit(btVector3(0, 0, 0));
  joint_->setAngularUpperLimit(btVector3(0, 0, 0));
  joint_->enableMotor(kAxis, true);
  joint_->setTargetVelocity(kAxis, 0.0);
  dynamics_.addConstraint(joint_.get(), true);
}

double HotStab::position() const { return (wMs_.inverse() * wMh()).translation().z(); }

double HotStab::depth() const { return engaged() ? std::max(0.0, spec_.insertionLength + position()) : 0.0; }

bool HotStab::seated() const { return engaged() && position() > -kSeatTolerance; }

void HotStab::beforeStep(const core::Vec3& water, double waterDensity, const core::Vec3& externalForce) {
  if (joint_) {
    const bool inDetent = position() > -spec_.detentTravel;
    joint_->setMaxMotorForce(kAxis, spec_.insertionFriction + (inDetent ? spec_.detentForce : 0.0));
  }
  device_.applyLoads(water, waterDensity, physics_, externalForce, core::Vec3::Zero());
}

void HotStab::afterStep() {
  const double s = position();
  if (joint_) {
    if (s < -spec_.insertionLength - 0.002) {  // the probe tip has left the mouth
      dynamics_.removeConstraint(joint_.get());
      joint_.reset();
    }
    return;
  }
  const core::Pose sMh = wMs_.inverse() * wMh();
  const double lateral = sMh.translation().head<2>().norm();
  const double tilt = std::acos(std::clamp(sMh.linear()(2, 2), -1.0, 1.0));
  const double inward = toEigen(device_.body().getLinearVelocity()).dot(wMs_.linear().col(2));
  const bool atMouth = s > -spec_.insertionLength - kMouthWindow && s < -spec_.insertionLength + 0.005;
  if (atMouth && inward > 0.0 && lateral < physics_.captureRadius && tilt < physics_.captureAngle) engage();
}

}  // namespace panelsim::physics
