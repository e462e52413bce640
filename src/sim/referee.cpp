#include "sim/referee.hpp"

#include <cmath>
#include <cstdio>

namespace panelsim::sim {

namespace {
// What the arm touched, from the pair's name ("part3–panel", "part4_jaw1–part2", "part2–vehicle",
// "part3–protective_bar").
std::string contactTarget(const model::World& world, const std::string& pair) {
  const std::size_t dash = pair.find("–");
  const std::string other = dash == std::string::npos ? "" : pair.substr(dash + std::string("–").size());
  if (other == "vehicle") return "the vehicle's hull";
  if (world.arm.linkIndex(other) >= 0) return "itself";
  for (const model::ObstacleSpec& o : world.spec.panel.obstacles)
    if (o.name == other) return "the obstacle " + o.name;
  return "the panel or a device it was not handling";
}
}  // namespace

Referee::Referee(std::shared_ptr<const model::World> world) : world_(std::move(world)) {}

core::Vec3 trueEndEffector(const model::World& world, const model::TrueState& truth) {
  const core::Pose wMb = truth.wMl[world.arm.baseLink];
  return wMb.inverse() * truth.wMl[world.arm.tipLink].translation();
}

void Referee::beginTask(model::Task task) {
  task_ = task;
  maxValveAngle_ = 0.0;
  peakInsertionForce_ = 0.0;
  connectorWasOut_ = false;
  violation_.clear();
  contactViolation_ = false;
}

void Referee::observe(const model::TrueState& truth) {
  maxValveAngle_ = std::max(maxValveAngle_, truth.valveAngle);
  connectorWasOut_ = connectorWasOut_ || truth.connectorDepth <= 0.0;
  if (task_ == model::Task::HotStab) peakInsertionForce_ = std::max(peakInsertionForce_, truth.insertionForce);
  const std::string touching = truth.armContact ? truth.contactDescription : "";
  if (!touching.empty() && touching != touching_) contacts_.push_back({truth.time, touching, truth.contactPoint});
  touching_ = touching;
  if (!violation_.empty()) return;
  char at[32];
  std::snprintf(at, sizeof at, " at t = %.2f s", truth.time);
  if (!truth.fault.empty()) {
    violation_ = "physics fault: " + truth.fault + at;
  } else if (truth.armContact) {
    violation_ = "the arm touched " + contactTarget(*world_, truth.contactDescription) + " (" + truth.contactDescription + ")" + at;
    contactViolation_ = true;
  } else {
    const double tolerance = world_->spec.referee.jointLimitTolerance;
    for (int i = 0; i < world_->arm.dof(); ++i) {
      const model::Joint& j = world_->arm.armJoint(i);
      if (truth.q[i] < j.lower - tolerance || truth.q[i] > j.upper + tolerance) {
        char b[128];
        std::snprintf(b, sizeof b, "joint %s at %.3f rad passed its limit [%.3f, %.3f]", j.name.c_str(), truth.q[i], j.lower, j.upper);
        violation_ = std::string(b) + at;
        break;
      }
    }
  }
}

void Referee::waypoint(model::Task task, const std::string& name, const core::Vec3& believed, const model::TrueState& truth) {
  const model::World& w = *world_;
  const core::Vec3 e = trueEndEffector(w, truth);
  // The true target: the waypoint on the object where it really is, in the true base frame. Both
  // tasks' waypoints are written in the device's frame on the panel (the hot-stab's as seated).
  const core::Pose bMo = truth.wMl[w.arm.baseLink].inverse() * truth.wMp * w.pMo(task);
  const core::Vec3 target = bMo * core::Vec3(0.0, 0.0, w.task(task).waypointOffset(name));
  errors_.push_back({model::taskName(task), name, truth.time, (e - believed).norm(), (e - target).norm()});
}

Verdict Referee::endTask(model::Task task, const model::TrueState& truth) {
  observe(truth);
  Verdict v = judge(task, truth);
  v.peakInsertionForce = task == model::Task::HotStab ? peakInsertionForce_ : 0.0;
  return v;
}

Verdict Referee::judge(model::Task task, const model::TrueState& truth) const {
  if (!violation_.empty()) return {false, violation_, 0.0, contactViolation_};
  const double tol = world_->spec.referee.valveTolerance;
  char b[160];
  if (task == model::Task::Valve) {
    const double range = world_->spec.panel.valve.range;
    if (maxValveAngle_ < range - tol) {
      std::snprintf(b, sizeof b, "the valve never opened: at most %.2f rad of %.2f", maxValveAngle_, range);
      return {false, b};
    }
    if (truth.valveAngle > tol) {
      std::snprintf(b, sizeof b, "the valve was left open at %.2f rad", truth.valveAngle);
      return {false, b};
    }
    return {true, ""};
  }
  if (!connectorWasOut_) return {false, "the connector never came out of its socket"};
  if (!truth.connectorSeated) {
    std::snprintf(b, sizeof b, "the connector was not seated at the end (%.3f m in)", truth.connectorDepth);
    return {false, b};
  }
  return {true, ""};
}

}  // namespace panelsim::sim
