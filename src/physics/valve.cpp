#include "physics/valve.hpp"

#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/collision_filter.hpp"

namespace panelsim::physics {

namespace {
core::Pose aboutStem(double angle) { return core::Pose(Eigen::AngleAxisd(angle, core::Vec3::UnitZ())); }
constexpr int kStem = 5;  // the 6-DOF constraint's rotation about z
}  // namespace

Valve::Valve(const model::ValveSpec& spec, const core::Pose& wMp, const model::TriangleMesh& mesh, const model::PhysicsSpec& physics,
             double waterDensity, btDiscreteDynamicsWorld& dynamics, ShapeStore& shapes)
    : spec_(spec),
      physics_(physics),
      dynamics_(dynamics),
      device_(mesh, spec.mass, wMp * spec.pMo * aboutStem(spec.initialAngle), physics, waterDensity, shapes, spec.stemInertia),
      wMclosed_(wMp * spec.pMo) {
  dynamics_.addRigidBody(&device_.body(), collisionGroup(BodyKind::Valve), collisionMask(BodyKind::Valve));
  // The joint frame sits at mid-range, so the stops are at ±range/2 (within Bullet's ±π).
  joint_ = std::make_unique<btGeneric6DofSpring2Constraint>(btTypedConstraint::getFixedBody(), device_.body(),
                                                            toBt(core::Pose(wMclosed_ * aboutStem(spec.range / 2))),
                                                            toBt(device_.cMo()));
  joint_->setLinearLowerLimit(btVector3(0, 0, 0));
  joint_->setLinearUpperLimit(btVector3(0, 0, 0));
  joint_->setAngularLowerLimit(btVector3(0, 0, -spec.range / 2));
  joint_->setAngularUpperLimit(btVector3(0, 0, spec.range / 2));
  joint_->enableMotor(kStem, true);
  joint_->setTargetVelocity(kStem, 0.0);
  dynamics_.addConstraint(joint_.get(), true);
}

Valve::~Valve() {
  dynamics_.removeConstraint(joint_.get());
  dynamics_.removeRigidBody(&device_.body());
}

void Valve::beforeStep(const Flow& flow, double externalTorque) {
  joint_->setMaxMotorForce(kStem, spec_.breakawayTorque + spec_.viscousFriction * std::abs(velocity()));
  const core::Vec3 axis = wMo().linear().col(2);
  device_.applyLoads(flow, physics_.gravity, core::Vec3::Zero(), externalTorque * axis);
}

double Valve::angle() const {
  // Rotation of the object frame from closed about the stem (the joint keeps the other axes).
  // Measured from mid-range so that the whole range (up to a full turn) reads without a wrap.
  const core::Mat3 R = (wMclosed_ * aboutStem(spec_.range / 2)).linear().transpose() * wMo().linear();
  return spec_.range / 2 + std::atan2(R(1, 0), R(0, 0));
}

double Valve::velocity() const {
  return toEigen(device_.body().getAngularVelocity()).dot(wMo().linear().col(2));
}

}  // namespace panelsim::physics
