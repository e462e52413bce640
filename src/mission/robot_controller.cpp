#include "mission/robot_controller.hpp"

#include "model/kinematics.hpp"

namespace panelsim::mission {
namespace {

control::CartesianGains gainsOf(const model::ControllerSpec& c) {
  control::CartesianGains g;
  g.gain = c.cartesianGain;
  g.tolerance = c.waypointTolerance;
  g.damping = c.damping;
  g.maxJointVelocity = c.maxJointVelocity;
  return g;
}

model::JointVector vectorOf(const std::vector<double>& v) {
  model::JointVector q(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) q[static_cast<int>(i)] = v[i];
  return q;
}

}  // namespace

RobotController::RobotController(std::shared_ptr<const model::World> world)
    : world_(world),
      vkcEnabled_(world->spec.controller.visualKinematicController),
      vkc_(world),
      objects_(world),
      cartesian_(world->arm, gainsOf(world->spec.controller), vectorOf(world->spec.controller.preferredPosture)),
      encoders_(model::JointVector::Zero(world->arm.dof())) {}

void RobotController::update(const model::Measurements& m) {
  encoders_ = m.encoders;
  jaw_ = m.jawEncoder;
  vkc_.update(m);
  if (vkc_.initialised()) objects_.update(m, vkc_.camera(), vkc_.bMc(), joints());
}

const model::JointVector& RobotController::joints() const {
  return vkcEnabled_ && vkc_.initialised() ? vkc_.joints() : encoders_;
}

core::Vec3 RobotController::endEffector() const { return model::tipPose(world_->arm, joints()).translation(); }

}  // namespace panelsim::mission
