#include "control/object_pose_service.hpp"

#include "core/error.hpp"
#include "model/kinematics.hpp"

namespace panelsim::control {

ObjectPoseService::ObjectPoseService(std::shared_ptr<const model::RobotModel> robot) : robot_(std::move(robot)) {}

void ObjectPoseService::start(model::Task task) {
  const std::string object = model::taskName(task);
  for (const auto& k : robot_->markers) {
    if (k.object != object) continue;
    marker_ = k.name;
    kMo_ = k.pose.inverse() * robot_->pMo(task);
    running_ = true;
    estimate_.reset();
    return;
  }
  throw core::InputError({robot_->source.string(), 0}, "markers", "no marker locates the " + object);
}

bool ObjectPoseService::update(const model::Measurements& m, const std::string& camera, const core::Pose& bMc, const model::JointVector& q) {
  if (!running_ || !m.newFrame || m.camera != camera) return false;
  for (const auto& d : m.detections) {
    if (d.marker != marker_) continue;
    ObjectEstimate e;
    e.time = m.time;
    e.cMo = d.cMm * kMo_;
    e.bMo = bMc * e.cMo;
    e.eMo = model::tipPose(robot_->arm, q).inverse() * e.bMo;
    estimate_ = e;
    return true;
  }
  return false;
}

}  // namespace panelsim::control
