#pragma once
// The object pose service of the seed paper: the valve's or the connector's pose from the marker
// beside it, seen by the same camera and detector as the gripper marker.
//   cMo = cMk · kMo     kMo = pMk⁻¹ · pMo as drawn (the robot model: marker and device on the panel)
//   bMo = bMc · cMo     with the visual kinematic controller's bMc
//   eMo = DK(q̂)⁻¹ · bMo with the controller's joint estimates q̂
// Started for one task and stopped on request: the paper stops it before the manipulation
// waypoint, where the arm covers the object and would cause wrong detections.
#include <memory>
#include <optional>
#include <string>

#include "model/messages.hpp"
#include "model/robot_model.hpp"

namespace panelsim::control {

struct ObjectEstimate {
  double time = 0.0;
  core::Pose cMo, bMo, eMo;
};

class ObjectPoseService {
 public:
  explicit ObjectPoseService(std::shared_ptr<const model::RobotModel> robot);

  // Starts locating the task's object (its estimate starts afresh). An InputError when the robot model
  // has no marker that locates it.
  void start(model::Task task);
  void stop() { running_ = false; }
  bool running() const { return running_; }

  // One tick: a new estimate when running and `m` holds a new detection of the object's marker
  // from `camera`. bMc and q are the visual kinematic controller's. True when it made one.
  bool update(const model::Measurements& m, const std::string& camera, const core::Pose& bMc, const model::JointVector& q);

  const std::optional<ObjectEstimate>& estimate() const { return estimate_; }

 private:
  std::shared_ptr<const model::RobotModel> robot_;
  bool running_ = false;
  std::string marker_;
  core::Pose kMo_;
  std::optional<ObjectEstimate> estimate_;
};

}  // namespace panelsim::control
