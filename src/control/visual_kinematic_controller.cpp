#include "control/visual_kinematic_controller.hpp"

#include "core/error.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"

namespace panelsim::control {

VisualKinematicController::VisualKinematicController(std::shared_ptr<const model::RobotModel> robot, const std::string& marker)
    : VisualKinematicController(robot, marker, VisualControllerOptions::of(robot->controller)) {}

VisualKinematicController::VisualKinematicController(std::shared_ptr<const model::RobotModel> robot, const std::string& marker,
                                                     VisualControllerOptions options)
    : robot_(std::move(robot)), options_(options), marker_(marker) {
  for (const auto& m : robot_->markers) {
    if (m.name != marker) continue;
    link_ = robot_->arm.linkIndex(m.attachedTo);
    lMm_ = m.pose;
  }
  if (link_ < 0) {
    throw core::InputError({robot_->source.string(), 0}, "markers." + marker, "the visual kinematic controller needs a marker on an arm link");
  }
  q_ = model::JointVector::Zero(robot_->arm.dof());
}

core::Pose VisualKinematicController::cMe(const core::Pose& cMm, double jaw) const {
  // eMl depends on the jaw only (the marker's link hangs below the wrist), but is evaluated at the
  // estimates so that a marker on any link is handled.
  const core::Pose eMl = model::tipPose(robot_->arm, q_).inverse() * model::linkPose(robot_->arm, q_, jaw, link_);
  return cMm * (eMl * lMm_).inverse();
}

core::Pose VisualKinematicController::bMe() const { return model::tipPose(robot_->arm, q_); }

const model::MarkerDetection* VisualKinematicController::findDetection(const model::Measurements& m) const {
  if (!m.newFrame) return nullptr;
  for (const auto& d : m.detections)
    if (d.marker == marker_) return &d;
  return nullptr;
}

void VisualKinematicController::deadReckon(const model::Measurements& m) {
  if (!hasEncoders_) {
    q_ = m.encoders;
    hasEncoders_ = true;
  } else {
    q_ += m.encoders - lastEncoders_;
  }
  lastEncoders_ = m.encoders;
  jaw_ = m.jawEncoder;
}

bool VisualKinematicController::initialise(const model::Measurements& m) {
  const model::MarkerDetection* d = findDetection(m);
  if (!d) return false;
  q_ = m.encoders;  // calibrated, by the caller's word
  lastEncoders_ = m.encoders;
  hasEncoders_ = true;
  jaw_ = m.jawEncoder;
  bMc_ = bMe() * cMe(d->cMm, jaw_).inverse();
  camera_ = m.camera;
  initialised_ = true;
  return true;
}

void VisualKinematicController::setCameraPose(const std::string& camera, const core::Pose& bMc) {
  camera_ = camera;
  bMc_ = bMc;
  initialised_ = true;
}

void VisualKinematicController::update(const model::Measurements& m) {
  deadReckon(m);
  const model::MarkerDetection* d = findDetection(m);
  if (!d) return;
  if (!initialised_ || m.camera != camera_) {
    lastStatus_ = CorrectionStatus::NotInitialised;
    return;
  }
  const core::Pose bMeSeen = bMc_ * cMe(d->cMm, jaw_);
  if (options_.maxJump > 0.0 && (bMeSeen.translation() - bMe().translation()).norm() > options_.maxJump) {
    lastStatus_ = CorrectionStatus::Jump;
    return;
  }
  const auto* analytic = robot_->analyticIk ? &*robot_->analyticIk : nullptr;
  // The marker fixes the tool's position and roll. On an arm with more joints than that, the
  // numeric solver's pull toward a preferred posture would move the joints the marker says
  // nothing about away from the arm's own (by up to 1 rad on worlds/arm6_tasks.yaml, folding the
  // true arm onto itself while the believed one moved freely): without it, the solver starts from
  // the dead-reckoned joints and changes them only as the sighting requires.
  model::IkOptions fromSighting;
  fromSighting.nullSpaceGain = 0.0;
  const model::IkResult ik = model::solvePoseIk(robot_->arm, bMeSeen, q_, analytic, fromSighting);
  if (!ik.solved()) {
    lastStatus_ = CorrectionStatus::Unreachable;
    return;
  }
  q_ += options_.blend * (ik.q - q_);
  lastStatus_ = CorrectionStatus::Applied;
  ++corrections_;
}

}  // namespace panelsim::control
