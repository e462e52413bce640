#include "physics/device_body.hpp"

#include <cmath>

#include "physics/bullet_convert.hpp"

namespace panelsim::physics {

DeviceBody::DeviceBody(const model::TriangleMesh& mesh, double mass, const core::Pose& wMo, const model::PhysicsSpec& physics,
                       double waterDensity, ShapeStore& shapes, double axisInertia, double margin) {
  MassProperties properties = meshMassProperties(mesh, mass);
  properties.inertia += axisInertia * core::Vec3::UnitZ() * core::Vec3::UnitZ().transpose();
  const PrincipalInertia principal = principalInertia(properties);
  cMo_ = principal.frame.inverse();
  const model::TriangleMesh inBody = mesh.transformed(cMo_);
  const Eigen::AlignedBox3d box = inBody.bounds();
  hydro_.mass = mass;
  hydro_.volume = mesh.volume();
  hydro_.addedMass = physics.addedMassCoefficient * waterDensity * hydro_.volume;
  hydro_.centreOfBuoyancy = meshMassProperties(inBody, 1.0).com;  // its centroid: the com, for uniform density
  hydro_.centreOfPressure = box.center();
  hydro_.quadraticDamping = boxQuadraticDamping(box.sizes() / 2.0, physics.linkDragCoefficient, waterDensity);

  auto compound = std::make_unique<btCompoundShape>();
  addMeshShapes(mesh, cMo_, margin >= 0.0 ? margin : physics.collisionMargin, *compound, shapes);
  // Bullet moves it with its added mass, spread like its own.
  const double inertial = mass + hydro_.addedMass;
  btRigidBody::btRigidBodyConstructionInfo info(inertial, nullptr, shapes.add(std::move(compound)),
                                                toBt(core::Vec3(principal.diagonal * (inertial / mass))));
  info.m_startWorldTransform = toBt(core::Pose(wMo * principal.frame));
  info.m_friction = std::sqrt(physics.contactFriction);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
}

core::Pose DeviceBody::wMo() const { return toEigen(body_->getCenterOfMassTransform()) * cMo_; }

void DeviceBody::applyLoads(const Flow& flow, double gravity, const core::Vec3& extraForce, const core::Vec3& extraTorque) {
  const core::Pose wMc = toEigen(body_->getCenterOfMassTransform());
  Wrench w = restoringWrench(hydro_, wMc, flow.density, gravity);
  w += hydrodynamicWrench(hydro_, wMc, toEigen(body_->getLinearVelocity()), toEigen(body_->getAngularVelocity()), flow);
  const core::Vec3 lever = wMo().translation() - wMc.translation();
  body_->applyCentralForce(toBt(core::Vec3(w.force + extraForce)));
  body_->applyTorque(toBt(core::Vec3(w.torque + extraTorque + lever.cross(extraForce))));
}

}  // namespace panelsim::physics
