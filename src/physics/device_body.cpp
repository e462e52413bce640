#include "physics/device_body.hpp"

#include <cmath>

#include "physics/bullet_convert.hpp"
#include "physics/hydrodynamics.hpp"

namespace panelsim::physics {

DeviceBody::DeviceBody(const model::TriangleMesh& mesh, double mass, const core::Pose& wMo, const model::PhysicsSpec& physics,
                       ShapeStore& shapes, double axisInertia)
    : mass_(mass), volume_(mesh.volume()) {
  MassProperties properties = meshMassProperties(mesh, mass);
  properties.inertia += axisInertia * core::Vec3::UnitZ() * core::Vec3::UnitZ().transpose();
  const PrincipalInertia principal = principalInertia(properties);
  cMo_ = principal.frame.inverse();
  auto compound = std::make_unique<btCompoundShape>();
  addMeshShapes(mesh, cMo_, physics.collisionMargin, *compound, shapes);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shapes.add(std::move(compound)), toBt(principal.diagonal));
  info.m_startWorldTransform = toBt(core::Pose(wMo * principal.frame));
  info.m_friction = std::sqrt(physics.contactFriction);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
  const Eigen::AlignedBox3d box = mesh.transformed(cMo_).bounds();
  halfExtents_ = box.sizes() / 2.0;
  dragCentre_ = box.center();
}

core::Pose DeviceBody::wMo() const { return toEigen(body_->getCenterOfMassTransform()) * cMo_; }

void DeviceBody::applyLoads(const core::Vec3& water, double waterDensity, const model::PhysicsSpec& physics,
                            const core::Vec3& extraForce, const core::Vec3& extraTorque) {
  const core::Pose wMc = toEigen(body_->getCenterOfMassTransform());
  const core::Vec3 com = wMc.translation();
  body_->applyCentralForce(btVector3(0, 0, -(mass_ - waterDensity * volume_) * physics.gravity));
  const core::Vec3 centre = wMc * dragCentre_;
  const core::Vec3 v = toEigen(body_->getVelocityInLocalPoint(toBt(core::Vec3(centre - com))));
  const core::Vec3 drag = bodyDrag(physics.linkDragCoefficient, waterDensity, wMc.linear(), halfExtents_, water - v);
  body_->applyCentralForce(toBt(core::Vec3(drag + extraForce)));
  const core::Vec3 origin = wMo().translation();
  body_->applyTorque(toBt(core::Vec3((centre - com).cross(drag) + extraTorque + (origin - com).cross(extraForce))));
}

}  // namespace panelsim::physics
