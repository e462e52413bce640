#pragma once
// Shared fixtures of the control tests: the default world, and measurements made from a true arm
// posture by the model alone (exact detections, as the `ideal` vision mode gives them).
#include <memory>

#include "core/random.hpp"
#include "model/kinematics.hpp"
#include "model/messages.hpp"
#include "model/world.hpp"

namespace panelsim::test {

inline std::shared_ptr<const model::World> defaultWorld() {
  static const auto world = model::compileWorld(model::defaultWorldSpec(PANELSIM_SOURCE_DIR));
  return world;
}

// The true bMc of the default world's arm camera, and its cMm for the gripper marker at (q, jaw).
inline core::Pose trueBMc(const model::World& world) { return world.spec.cameras.front().pose; }
inline core::Pose trueCMm(const model::World& world, const model::JointVector& q, double jaw) {
  const model::MarkerSpec& m = world.spec.markers.front();
  return trueBMc(world).inverse() * model::linkPose(world.arm, q, jaw, world.arm.linkIndex(m.attachedTo)) * m.pose;
}

// Whether the default camera (640×480, f 425.74) sees the gripper marker well: in the image with
// a margin, facing the camera within 60°, between `near` and `far` metres.
inline bool markerInView(const model::World& world, const model::JointVector& q, double jaw, double near = 0.3, double far = 1.2) {
  const core::Pose cMm = trueCMm(world, q, jaw);
  const core::Vec3 t = cMm.translation();
  if (t.z() <= 0.0 || t.norm() < near || t.norm() > far) return false;
  const double u = 425.74 * t.x() / t.z() + 320, v = 425.74 * t.y() / t.z() + 240;
  if (u < 40 || u > 600 || v < 40 || v > 440) return false;
  return cMm.linear().col(2).dot(-t.normalized()) > std::cos(60.0 * M_PI / 180.0);
}

inline double tipError(const model::World& world, const model::JointVector& estimate, const model::JointVector& truth) {
  return (model::tipPose(world.arm, estimate).translation() - model::tipPose(world.arm, truth).translation()).norm();
}

// Measurements of the true posture: encoders = q + offset, and an exact gripper detection when
// `seen` (a new frame of the arm camera).
inline model::Measurements measure(const model::World& world, double time, const model::JointVector& q, double jaw,
                                   const model::JointVector& offset, bool seen) {
  model::Measurements m;
  m.time = time;
  m.encoders = q + offset;
  m.jawEncoder = jaw;
  m.currents = model::JointVector::Zero(q.size());
  m.camera = "arm_camera";
  m.newFrame = true;
  if (seen) {
    model::MarkerDetection d;
    d.marker = "gripper";
    d.cMm = trueCMm(world, q, jaw);
    m.detections.push_back(d);
  }
  return m;
}

// Random joints within the limits at which the camera sees the marker (jaw given).
inline model::JointVector postureInView(const model::World& world, core::RandomStream& rng, double jaw, double near, double far) {
  for (;;) {
    model::JointVector q(world.arm.dof());
    for (int i = 0; i < world.arm.dof(); ++i) q[i] = rng.uniform(world.arm.armJoint(i).lower, world.arm.armJoint(i).upper);
    if (markerInView(world, q, jaw, near, far)) return q;
  }
}

}  // namespace panelsim::test
