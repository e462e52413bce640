#include "physics/hydrodynamics.hpp"

namespace panelsim::physics {

Wrench vehicleHydrodynamics(const model::VehicleSpec& vehicle, double waterDensity, const core::Pose& wMa,
                            const core::Vec3& v, const core::Vec3& omega, const core::Vec3& water) {
  const core::Mat3& wRa = wMa.linear();
  const core::Vec3 vr = wRa.transpose() * (water - v);  // relative water velocity, vehicle frame
  const core::Vec3 w = wRa.transpose() * omega;
  core::Vec3 force, torque;
  for (int i = 0; i < 3; ++i) {
    const double drag = 0.5 * waterDensity * vehicle.dragCoefficient * vehicle.projectedArea[i];
    force[i] = (drag + vehicle.quadraticDampingLinear) * std::abs(vr[i]) * vr[i];
    torque[i] = -(vehicle.linearDampingRotational + vehicle.quadraticDampingRotational * std::abs(w[i])) * w[i];
  }
  return {wRa * force, wRa * torque};
}

Wrench dockWrench(const model::DockSpec& dock, const core::Pose& wMa, const core::Pose& wManchor, const core::Vec3& v,
                  const core::Vec3& omega) {
  const core::Vec3 dp = wMa.translation() - wManchor.translation();
  // Rotation vector from the anchor's orientation to the vehicle's, in the world frame.
  const core::Vec3 theta = wManchor.linear() * core::rotationLog(wManchor.linear().transpose() * wMa.linear());
  return {-dock.linearStiffness * dp - dock.linearDamping * v, -dock.angularStiffness * theta - dock.angularDamping * omega};
}

core::Vec3 bodyDrag(double dragCoefficient, double waterDensity, const core::Mat3& wRb, const core::Vec3& halfExtents,
                    const core::Vec3& relativeWater) {
  const double speed = relativeWater.norm();
  if (speed == 0.0) return core::Vec3::Zero();
  // Area of a box seen along the flow: each face pair contributes its area × |cos| to the normal.
  const core::Vec3 u = wRb.transpose() * relativeWater / speed;
  const core::Vec3& h = halfExtents;
  const double area = 4.0 * (h.y() * h.z() * std::abs(u.x()) + h.x() * h.z() * std::abs(u.y()) + h.x() * h.y() * std::abs(u.z()));
  return 0.5 * waterDensity * dragCoefficient * area * speed * relativeWater;
}

}  // namespace panelsim::physics
