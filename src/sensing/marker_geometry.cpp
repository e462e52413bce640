#include "sensing/marker_geometry.hpp"

#include "model/kinematics.hpp"

namespace panelsim::sensing {

std::array<core::Vec3, 4> markerCorners(double size) {
  const double h = 0.5 * size;
  return {core::Vec3(-h, h, 0.0), core::Vec3(h, h, 0.0), core::Vec3(h, -h, 0.0), core::Vec3(-h, -h, 0.0)};
}

MarkerSet::MarkerSet(const model::World& world) : world_(&world), specs_(world.spec.markers) {
  for (const auto& m : specs_) {
    link_.push_back(m.attachedTo == "panel" ? -1 : world.arm.linkIndex(m.attachedTo));
    nominalSize_.push_back(world.robot->marker(m.name)->size);  // deviations rename no marker
  }
}

int MarkerSet::find(const std::string& dictionary, int id) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].id == id && specs_[i].dictionary == dictionary) return static_cast<int>(i);
  return -1;
}

core::Pose MarkerSet::wMm(std::size_t i, const model::TrueState& state) const {
  if (link_[i] < 0) return state.wMp * specs_[i].pose;
  return state.wMl[link_[i]] * specs_[i].pose;
}

core::Pose vehicleMotionUndone(const model::TrueState& state, double dt) {
  const core::Vec3 v = state.vehicleTwist.head<3>(), w = state.vehicleTwist.tail<3>();
  core::Pose D = core::Pose::Identity();
  if (w.norm() > 0.0) D.linear() = Eigen::AngleAxisd(-w.norm() * dt, w.normalized()).toRotationMatrix();
  const core::Vec3 c = state.wMa.translation();  // the twist's angular part turns about the vehicle
  D.translation() = c - v * dt - D.linear() * c;
  return D;
}

core::Pose MarkerSet::wMmBefore(std::size_t i, const model::TrueState& state, double dt) const {
  if (link_[i] < 0) return wMm(i, state);  // the panel stands still
  // An arm link moves with the vehicle and with its joints.
  const model::JointVector qBefore = state.q - state.qdot * dt;
  const double jawBefore = state.jaw - state.jawVelocity * dt;
  const core::Pose bMlNow = model::linkPose(world_->arm, state.q, state.jaw, link_[i]);
  const core::Pose bMlBefore = model::linkPose(world_->arm, qBefore, jawBefore, link_[i]);
  return vehicleMotionUndone(state, dt) * state.wMl[link_[i]] * bMlNow.inverse() * bMlBefore * specs_[i].pose;
}

}  // namespace panelsim::sensing
