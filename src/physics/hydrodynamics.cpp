#include "physics/hydrodynamics.hpp"

namespace panelsim::physics {

Wrench hydrodynamicWrench(const HydroBody& body, const core::Pose& wMb, const core::Vec3& v, const core::Vec3& omega, const Flow& flow) {
  const core::Mat3& wRb = wMb.linear();
  // Velocity of the water relative to the body at the centre of pressure, in the body axes
  // (−ν_r: the damping force is along it).
  const core::Vec3 leverCp = wRb * body.centreOfPressure;
  const core::Vec3 relative = wRb.transpose() * (flow.velocity - v - omega.cross(leverCp));
  const core::Vec3 w = wRb.transpose() * omega;
  core::Vec3 force, torque;
  for (int i = 0; i < 3; ++i) {
    force[i] = (body.linearDamping[i] + body.quadraticDamping[i] * std::abs(relative[i])) * relative[i];
    torque[i] = -(body.linearDamping[3 + i] + body.quadraticDamping[3 + i] * std::abs(w[i])) * w[i];
  }
  Wrench out{wRb * force, wRb * torque + leverCp.cross(wRb * force)};
  // Froude–Krylov and the added mass's reaction to the water's acceleration, at the centre of buoyancy.
  const core::Vec3 inertial = (flow.density * body.volume + body.addedMass) * flow.acceleration;
  out.force += inertial;
  out.torque += (wRb * body.centreOfBuoyancy).cross(inertial);
  return out;
}

Wrench restoringWrench(const HydroBody& body, const core::Pose& wMb, double waterDensity, double gravity) {
  const core::Vec3 weight(0.0, 0.0, -body.mass * gravity), buoyancy(0.0, 0.0, waterDensity * body.volume * gravity);
  const core::Mat3& wRb = wMb.linear();
  return {weight + buoyancy, (wRb * body.centreOfMass).cross(weight) + (wRb * body.centreOfBuoyancy).cross(buoyancy)};
}

Eigen::Matrix<double, 6, 1> boxQuadraticDamping(const core::Vec3& h, double dragCoefficient, double waterDensity) {
  Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
  const double half = 0.5 * waterDensity * dragCoefficient;
  d[0] = half * 4.0 * h.y() * h.z();
  d[1] = half * 4.0 * h.x() * h.z();
  d[2] = half * 4.0 * h.x() * h.y();
  return d;
}

HydroBody vehicleHydroBody(const model::VehicleSpec& vehicle, double waterDensity) {
  HydroBody b;
  b.mass = vehicle.mass;
  b.volume = vehicle.mass / waterDensity;
  b.addedMass = vehicle.addedMass;
  b.centreOfMass = vehicle.com;
  b.centreOfBuoyancy = vehicle.buoyancyCentre;
  b.centreOfPressure = vehicle.pressureCentre;
  b.linearDamping << core::Vec3::Constant(vehicle.linearDampingLinear), core::Vec3::Constant(vehicle.linearDampingRotational);
  b.quadraticDamping << core::Vec3::Constant(vehicle.quadraticDampingLinear), core::Vec3::Constant(vehicle.quadraticDampingRotational);
  return b;
}

Wrench dockWrench(const model::DockSpec& dock, const core::Pose& wMa, const core::Pose& wManchor, const core::Vec3& v,
                  const core::Vec3& omega) {
  const core::Vec3 dp = wMa.translation() - wManchor.translation();
  // Rotation vector from the anchor's orientation to the vehicle's, in the world frame.
  const core::Vec3 theta = wManchor.linear() * core::rotationLog(wManchor.linear().transpose() * wMa.linear());
  return {-dock.linearStiffness * dp - dock.linearDamping * v, -dock.angularStiffness * theta - dock.angularDamping * omega};
}

}  // namespace panelsim::physics
