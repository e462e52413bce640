#pragma once
// The robot's own control stack, as it runs on the vehicle: the visual kinematic controller that
// corrects the joint readings, the object pose service, and the Cartesian servo. It sees
// measurements only. With the visual kinematic controller switched off (controller.
// visual_kinematic_controller: false, `--no-vkc`) the joints it believes are the encoders'
// readings; bMc is still calibrated, since the object service needs it.
#include <memory>

#include "control/cartesian_controller.hpp"
#include "control/object_pose_service.hpp"
#include "control/visual_kinematic_controller.hpp"

namespace panelsim::mission {

class RobotController {
 public:
  explicit RobotController(std::shared_ptr<const model::RobotModel> robotModel);

  // Every control tick, with the tick's measurements.
  void update(const model::Measurements& m);

  // The joints the robot believes it has, and its end-effector there (base frame).
  const model::JointVector& joints() const;
  core::Vec3 endEffector() const;
  double jaw() const { return jaw_; }

  control::VisualKinematicController& vkc() { return vkc_; }
  control::ObjectPoseService& objects() { return objects_; }
  const control::CartesianController& cartesian() const { return cartesian_; }
  bool vkcEnabled() const { return vkcEnabled_; }

 private:
  std::shared_ptr<const model::RobotModel> model_;
  bool vkcEnabled_;
  control::VisualKinematicController vkc_;
  control::ObjectPoseService objects_;
  control::CartesianController cartesian_;
  model::JointVector encoders_;
  double jaw_ = 0.0;
};

}  // namespace panelsim::mission
