#include "mission/robot_controller.hpp"

#include "model/kinematics.hpp"

namespace panelsim::mission {
namespace {

model::JointVector vectorOf(const std::vector<double>& v) {
  model::JointVector q(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) q[static_cast<int>(i)] = v[i];
  return q;
}

}  // namespace

RobotController::RobotController(std::shared_ptr<const model::RobotModel> robotModel, std::shared_ptr<const control::ArmServo> servo)
    : model_(robotModel),
      vkcEnabled_(robotModel->controller.visualKinematicController),
      vkc_(robotModel),
      objects_(robotModel),
      cartesian_(robotModel->arm, control::CartesianGains::of(robotModel->controller), vectorOf(robotModel->controller.preferredPosture)),
      servo_(std::move(servo)),
      encoders_(model::JointVector::Zero(robotModel->arm.dof())) {}

void RobotController::update(const model::Measurements& m) {
  encoders_ = m.encoders;
  jaw_ = m.jawEncoder;
  vkc_.update(m);
  if (vkc_.initialised()) objects_.update(m, vkc_.camera(), vkc_.bMc(), joints());
}

const model::JointVector& RobotController::joints() const {
  return vkcEnabled_ && vkc_.initialised() ? vkc_.joints() : encoders_;
}

core::Vec3 RobotController::endEffector() const { return model::tipPose(model_->arm, joints()).translation(); }

}  // namespace panelsim::mission
