#pragma once
// The robot's own control stack, as it runs on the vehicle: the visual kinematic controller that
// corrects the joint readings, the object pose service, and the Cartesian servo. It sees
// measurements only. With the visual kinematic controller switched off (controller.
// visual_kinematic_controller: false, `--no-vkc`) the joints it believes are the encoders'
// readings; bMc is still calibrated, since the object service needs it. A user's own servo
// (control::ArmServo) may replace the Cartesian one; it gets the same belief.
#include <memory>

#include "control/cartesian_controller.hpp"
#include "control/object_pose_service.hpp"
#include "control/visual_kinematic_controller.hpp"

namespace panelsim::mission {

class RobotController {
 public:
  // `servo`: the user's own in place of the Cartesian servo (null: the Cartesian servo).
  explicit RobotController(std::shared_ptr<const model::RobotModel> robotModel, std::shared_ptr<const control::ArmServo> servo = nullptr);

  // Every control tick, with the tick's measurements.
  void update(const model::Measurements& m);

  // The joints the robot believes it has, and its end-effector there (base frame).
  const model::JointVector& joints() const;
  core::Vec3 endEffector() const;
  double jaw() const { return jaw_; }

  control::VisualKinematicController& vkc() { return vkc_; }
  control::ObjectPoseService& objects() { return objects_; }
  // What drives the end-effector toward a waypoint or holds it in place.
  const control::ArmServo& servo() const { return servo_ ? *servo_ : cartesian_; }
  bool vkcEnabled() const { return vkcEnabled_; }

 private:
  std::shared_ptr<const model::RobotModel> model_;
  bool vkcEnabled_;
  control::VisualKinematicController vkc_;
  control::ObjectPoseService objects_;
  control::CartesianController cartesian_;
  std::shared_ptr<const control::ArmServo> servo_;
  model::JointVector encoders_;
  double jaw_ = 0.0;
};

}  // namespace panelsim::mission
