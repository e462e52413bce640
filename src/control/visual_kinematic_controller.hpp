#pragma once
// The visual kinematic controller of the seed paper (../shared/FACTS.md, "The method being
// simulated"): a camera on the arm base watches a marker on the gripper and the arm's joint
// readings are replaced by the joints the marker says the arm has.
//
//   cMe = cMm · mMe(α)        mMe(α) = (eMl(α) · lMm)⁻¹, l the link that carries the marker
//                             (part4_jaw2: it moves with the jaw opening α), lMm as drawn (the robot model)
//   initialise:  bMc = bMe · cMe⁻¹      bMe = DK(encoders), in a posture where the marker is seen,
//                                       while the arm is known to be calibrated
//   every later detection:  bMe = bMc · cMe,  q = IK(bMe),  the joint estimates become q
//   between detections:     the estimates move by the encoders' increments (dead reckoning)
//
// It reads model::Measurements only, never the truth. Filtering beyond the paper is opt-in
// (VisualControllerOptions), so the published method can be studied as it is.
#include <memory>
#include <optional>
#include <string>

#include "model/messages.hpp"
#include "model/robot_model.hpp"

namespace panelsim::control {

// From the robot's controller.vkc_* keys (their defaults live in ControllerSpec).
struct VisualControllerOptions {
  // m: a detection whose bMe lies farther than this from the dead-reckoned bMe is ignored
  // (0: none is, as in the paper).
  double maxJump;
  // Fraction of the correction applied at each detection (1: the estimates are replaced, as in
  // the paper; less blends them toward the visual joints).
  double blend;
  static VisualControllerOptions of(const model::ControllerSpec& c) { return {c.vkcMaxJump, c.vkcBlend}; }
};

// What happened to the last detection of the marker.
enum class CorrectionStatus { None, Applied, Unreachable, Jump, NotInitialised };

class VisualKinematicController {
 public:
  // The controller for the marker `marker` (attached to an arm link; an InputError otherwise),
  // tuned by the robot model's controller keys.
  explicit VisualKinematicController(std::shared_ptr<const model::RobotModel> robot, const std::string& marker = "gripper");
  VisualKinematicController(std::shared_ptr<const model::RobotModel> robot, const std::string& marker, VisualControllerOptions options);

  // bMc = bMe · cMe⁻¹ from the encoders and a detection of the marker in `m`: call it while the
  // arm is calibrated. False, and nothing changes, when `m` has no such detection.
  bool initialise(const model::Measurements& m);
  // A bMc known otherwise (a calibration from an earlier run), for the camera named `camera`.
  void setCameraPose(const std::string& camera, const core::Pose& bMc);

  // One control tick: dead reckoning on the encoders, then the correction when `m` holds a new
  // detection of the marker from the calibrated camera.
  void update(const model::Measurements& m);

  bool initialised() const { return initialised_; }
  const core::Pose& bMc() const { return bMc_; }
  const std::string& camera() const { return camera_; }
  const model::JointVector& joints() const { return q_; }  // the estimates (slew, shoulder, elbow, wrist)
  double jaw() const { return jaw_; }
  core::Pose bMe() const;  // DK of the estimates
  // cMe for a detection of the marker at jaw opening α.
  core::Pose cMe(const core::Pose& cMm, double jaw) const;

  CorrectionStatus lastStatus() const { return lastStatus_; }
  int corrections() const { return corrections_; }

 private:
  const model::MarkerDetection* findDetection(const model::Measurements& m) const;
  void deadReckon(const model::Measurements& m);

  std::shared_ptr<const model::RobotModel> robot_;
  VisualControllerOptions options_;
  std::string marker_;
  int link_ = -1;
  core::Pose lMm_;
  bool initialised_ = false;
  std::string camera_;
  core::Pose bMc_ = core::Pose::Identity();
  bool hasEncoders_ = false;
  model::JointVector q_, lastEncoders_;
  double jaw_ = 0.0;
  CorrectionStatus lastStatus_ = CorrectionStatus::None;
  int corrections_ = 0;
};

}  // namespace panelsim::control
