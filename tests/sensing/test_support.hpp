#pragma once
// Shared fixtures of the sensing tests: worlds built in code (compileWorld validates them as a
// world file is: model/validate.hpp), and true states placing a marker where a test wants it
// relative to the camera.
#include <filesystem>
#include <memory>

#include "model/world.hpp"
#include "sensing/camera.hpp"
#include "sensing/kinematic_state.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

inline std::shared_ptr<const model::World> defaultWorld() {
  static const auto world = model::compileWorld(model::defaultWorldSpec(sourceDir()));
  return world;
}

// A world whose only marker ("gripper", `size` m with the gripper's quiet zone) lies on the panel's
// face at its origin: a state can then put the marker anywhere by moving the panel (see markerAt).
// `deviations`: how the truth differs from that.
inline std::shared_ptr<const model::World> singleMarkerWorld(const model::VisionSpec& vision = {}, double size = 0.05,
                                                             const model::DeviationSpec& deviations = {}) {
  model::WorldSpec spec = model::defaultWorldSpec(sourceDir());
  model::MarkerSpec marker = spec.markers.front();
  marker.attachedTo = "panel";
  marker.pose = core::Pose::Identity();
  marker.size = size;
  spec.markers = {marker};
  spec.vision = vision;
  return model::compileWorld(spec, deviations);
}

// A state of a singleMarkerWorld with the marker at cMm from the camera `camera`.
inline model::TrueState markerAt(const model::World& world, const sensing::Camera& camera, const core::Pose& cMm) {
  model::TrueState s = sensing::kinematicState(world, world.initialArmPosture(model::Task::Valve), 0.0);
  s.wMp = camera.wMc(s.wMa) * cMm;
  return s;
}

// cMm for a marker at `range` m along the ray through pixel (u, v), its normal turned `angle` rad
// away from the camera about the axis (cos a, sin a, 0) of the marker's face, and spun `spin` rad
// about its own normal.
inline core::Pose viewPose(const sensing::Camera& camera, double u, double v, double range, double angle, double axisAngle, double spin) {
  const core::Vec3 ray = camera.rayPinhole(u, v);
  // Face-on: the marker's z points back along the ray; x roughly along the image x.
  const core::Vec3 z = -ray;
  const core::Vec3 x = core::Vec3::UnitX().cross(z).cross(z).normalized() * -1.0;
  const core::Vec3 y = z.cross(x);
  core::Mat3 R;
  R << x, y, z;
  const core::Vec3 axis(std::cos(axisAngle), std::sin(axisAngle), 0.0);
  R = R * Eigen::AngleAxisd(angle, axis).toRotationMatrix() * Eigen::AngleAxisd(spin, core::Vec3::UnitZ()).toRotationMatrix();
  return core::poseFromRt(R, ray * range);
}

}  // namespace panelsim::test
