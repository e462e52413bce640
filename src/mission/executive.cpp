#include "mission/executive.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/ik.hpp"
#include "model/kinematics.hpp"

namespace panelsim::mission {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

// Joint-space P motion toward q*, the fastest joint at most vmax (the direction kept).
model::JointVector jointStep(const model::JointVector& q, const model::JointVector& target, double gain, double vmax) {
  model::JointVector qdot = gain * (target - q);
  const double fastest = qdot.cwiseAbs().maxCoeff();
  if (fastest > vmax) qdot *= vmax / fastest;
  return qdot;
}

}  // namespace

Executive::Executive(sim::RobotPort& port, RobotController& robot, const model::RobotModel& robotModel, double timeLimit,
                     std::function<void(const PhaseRecord&)> onPhase)
    : port_(port), robot_(robot), model_(robotModel), timeLimit_(timeLimit), onPhase_(std::move(onPhase)) {
  robot_.update(port_.measurements());
  wristHold_ = robot_.joints()[model_.arm.dof() - 1];
  gripper_ = 0.0;
  lastCommands_.jointVelocity = model::JointVector::Zero(model_.arm.dof());
  lastCommands_.gripper = gripper_;
}

void Executive::beginTask(model::Task task) {
  task_ = task;
  taskStart_ = phases_.size();
  located_ = false;
  wristHold_ = robot_.joints()[model_.arm.dof() - 1];
}

const PhaseRecord* Executive::failure() const {
  for (std::size_t i = taskStart_; i < phases_.size(); ++i)
    if (!phases_[i].ok) return &phases_[i];
  return nullptr;
}

bool Executive::begin(const std::string& phase) {
  phase_ = phase;
  phaseReported_ = false;
  phases_.push_back({taskName(), phase, port_.time(), port_.time(), true, ""});
  return true;
}

bool Executive::end(bool ok, const std::string& reason) {
  PhaseRecord& p = phases_.back();
  if (!phaseReported_) port_.report(telemetry(lastCommands_));
  phaseReported_ = true;
  target_.reset();
  p.end = port_.time();
  p.ok = ok;
  p.reason = reason;
  if (onPhase_) onPhase_(p);
  if (!ok) tick(model::JointVector::Zero(model_.arm.dof()));  // stop the arm
  return ok;
}

void Executive::abort(const std::string& reason) {
  if (phases_.size() <= taskStart_) begin(phase_);  // (every tick is inside a phase; this is a guard)
  PhaseRecord& p = phases_.back();
  p.end = port_.time();
  p.ok = false;
  p.reason = reason;
  if (onPhase_) onPhase_(p);
}

bool Executive::recordInstant(const std::string& phase, bool ok, const std::string& reason) {
  begin(phase);
  return end(ok, reason);
}

bool Executive::timedOut(double start, double timeout, std::string& reason) const {
  if (port_.time() >= timeLimit_) {
    reason = format("the trial's simulated-time limit (%.0f s) passed", timeLimit_);
    return true;
  }
  if (port_.time() - start >= timeout) {
    reason = format("not done within %.0f s", timeout);
    return true;
  }
  return false;
}

void Executive::tick(const model::JointVector& qdot) {
  // A user's own servo (control::ArmServo) may get the size wrong: a clear error, not Eigen's abort.
  if (qdot.size() != model_.arm.dof()) {
    throw std::invalid_argument("the arm servo gave " + std::to_string(qdot.size()) + " joint velocities for an arm of " +
                                std::to_string(model_.arm.dof()) + " joints");
  }
  model::Commands c;
  c.jointVelocity = qdot;
  c.gripper = gripper_;
  port_.command(c);
  port_.report(telemetry(c));
  lastCommands_ = c;
  phaseReported_ = true;
  port_.tick();
  robot_.update(port_.measurements());
  // Tracking: each new estimate of a running object service becomes the target (after locating).
  const auto& e = robot_.objects().estimate();
  if (model_.controller.trackObject && robot_.objects().running() && lastEstimate_ >= 0.0 && e && e->time > lastEstimate_) {
    bMo_ = e->bMo;
    lastEstimate_ = e->time;
    lastLocated_ = Located{task_, bMo_};
    beliefs_.push_back({taskName(), port_.time(), bMo_});
  }
}

sim::Telemetry Executive::telemetry(const model::Commands& commands) const {
  sim::Telemetry t{taskName(), phase_, robot_.joints(), commands, robot_.jaw(), std::nullopt, target_};
  if (located_) t.bMo = bMo_;
  return t;
}

core::Vec3 Executive::waypoint(const std::string& name) const {
  return bMo_ * core::Vec3(0.0, 0.0, model_.task(task_).waypointOffset(name));
}

bool Executive::initialiseVisualController() {
  begin("initialise");
  const double start = port_.time();
  std::string why;
  while (!robot_.vkc().initialise(port_.measurements())) {
    if (timedOut(start, model_.controller.initialiseTimeout, why)) return end(false, "the gripper marker was not seen to calibrate bMc (" + why + ")");
    tick(model::JointVector::Zero(model_.arm.dof()));
  }
  return end(true);
}

bool Executive::locateObject(const std::string& phase) {
  begin(phase);
  robot_.objects().start(task_);
  port_.setObjectDetection(true);
  const double start = port_.time();
  double first = -1.0, last = -1.0;
  core::Vec3 sum = core::Vec3::Zero();
  Eigen::Vector4d quaternions = Eigen::Vector4d::Zero();
  int n = 0;
  std::string why;
  const model::ControllerSpec& c = model_.controller;
  while (first < 0.0 || port_.time() - first < c.locateTime || n < c.locateSightings) {
    if (timedOut(start, c.locateTime + c.locateTimeout, why)) {
      return end(false, n ? "too few sightings of the object marker (" + std::to_string(n) + ")" : "the object marker was not seen (" + why + ")");
    }
    tick(model::JointVector::Zero(model_.arm.dof()));
    const auto& e = robot_.objects().estimate();
    if (!e || e->time == last) continue;
    last = e->time;
    if (first < 0.0) first = e->time;
    // The mean of the estimates: positions averaged, rotations by their sign-aligned quaternions.
    sum += e->bMo.translation();
    Eigen::Quaterniond q(e->bMo.linear());
    if (n && q.coeffs().dot(quaternions) < 0) q.coeffs() *= -1.0;
    quaternions += q.coeffs();
    ++n;
  }
  bMo_ = core::poseFromRt(Eigen::Quaterniond(quaternions.normalized()).toRotationMatrix(), sum / n);
  located_ = true;
  lastEstimate_ = last;
  lastLocated_ = Located{task_, bMo_};
  beliefs_.push_back({taskName(), port_.time(), bMo_});
  return end(true);
}

void Executive::stopObjectService() {
  begin("stop_object_service");
  lastEstimate_ = -1.0;
  robot_.objects().stop();
  port_.setObjectDetection(false);
  end(true);
}

bool Executive::reachWaypoint(const std::string& phase, const std::string& name, double tolerance, bool stallExit) {
  begin(phase);
  core::Vec3 target = waypoint(name);
  target_ = target;
  // A waypoint beyond the arm fails at once, rather than after the servo has pushed at the joint
  // limits until its timeout. (Within the tolerance of it is near enough: the servo stops there.
  // A push that ends on a stall aims past where it will stop, so its target may lie beyond.)
  if (!stallExit) {
    const model::IkResult ik =
        model_.analyticIk ? model::solvePoseIk(model_.arm, core::poseFromRt(bMo_.linear(), target), robot_.joints(), &*model_.analyticIk)
                          : model::solvePositionIkNumeric(model_.arm, target, wristHold_, robot_.joints());
    if (!ik.solved() && ik.positionError > tolerance) {
      return end(false, format("out of reach (believed): the arm's nearest point is %.1f cm from it", 100.0 * ik.positionError));
    }
  }
  const double start = port_.time();
  const model::ControllerSpec& c = model_.controller;
  double best = INFINITY, bestTime = start;
  std::string why;
  while (true) {
    target = waypoint(name);  // the object's estimate moves while it is tracked (controller.track_object)
    target_ = target;
    const double distance = (target - robot_.endEffector()).norm();
    if (distance < best - c.stallProgress) {
      best = distance;
      bestTime = port_.time();
    }
    const bool stalled = stallExit && port_.time() - bestTime > c.stallTime;
    if (distance < tolerance || stalled) {
      port_.waypointReached(taskName(), name, robot_.endEffector());
      return end(true);
    }
    if (timedOut(start, model_.controller.waypointTimeout, why)) {
      return end(false, format("still %.1f cm away (believed): ", 100.0 * distance) + why);
    }
    tick(robot_.servo().jointVelocity(robot_.joints(), target, wristHold_));
  }
}

bool Executive::followPath(const std::string& phase, const std::vector<model::JointVector>& path) {
  begin(phase);
  const double start = port_.time();
  std::string why;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const model::ControllerSpec& c = model_.controller;
    while ((path[k] - robot_.joints()).cwiseAbs().maxCoeff() > c.pathTolerance) {
      if (timedOut(start, c.pathTimeout, why)) {
        return end(false, "path point " + std::to_string(k) + " of " + std::to_string(path.size() - 1) + ": " + why);
      }
      tick(jointStep(robot_.joints(), path[k], c.jointGain, c.maxJointVelocity));
    }
  }
  wristHold_ = path.back()[model_.arm.dof() - 1];
  return end(true);
}

bool Executive::moveToPosture(const std::string& phase, const model::JointVector& q) {
  return followPath(phase, {robot_.joints(), q});
}

bool Executive::moveGripper(const std::string& phase, double command) {
  begin(phase);
  gripper_ = command;
  const model::ControllerSpec& c = model_.controller;
  const core::Vec3 hold = robot_.endEffector();
  const double start = port_.time();
  double reference = robot_.jaw(), referenceTime = start;
  std::string why;
  // Done when the jaw has settled: open, closed, or stopped on what it holds.
  while (true) {
    tick(robot_.servo().jointVelocity(robot_.joints(), hold, wristHold_));
    if (std::abs(robot_.jaw() - reference) > c.gripperSettleMotion) {
      reference = robot_.jaw();
      referenceTime = port_.time();
    } else if (port_.time() - referenceTime >= c.gripperSettleTime && port_.time() - start >= c.gripperSettleTime) {
      return end(true);
    }
    if (timedOut(start, c.gripperTimeout, why)) return end(false, "the jaw did not settle: " + why);
  }
}

bool Executive::turnWrist(const std::string& phase, double velocity, bool byCurrent, double stopAngle, double limitAngle) {
  begin(phase);
  const int wrist = model_.arm.dof() - 1;
  const core::Vec3 hold = robot_.endEffector();
  const double start = port_.time();
  const model::ControllerSpec& c = model_.controller;
  const double threshold = c.currentThreshold;
  const double timeout = std::abs(limitAngle - robot_.joints()[wrist]) / std::abs(velocity) + c.turnTimeoutMargin;
  const auto past = [&](double angle) { return velocity > 0 ? robot_.joints()[wrist] >= angle : robot_.joints()[wrist] <= angle; };
  int above = 0;
  std::string why;
  while (true) {
    // Ticks in a row over the threshold, after the start-up transient, count as the stop.
    above = std::abs(port_.measurements().currents[wrist]) > threshold ? above + 1 : 0;
    const bool done = byCurrent ? (above >= c.currentTicks && port_.time() - start > c.currentDelay) : past(stopAngle);
    if (done) {
      wristHold_ = robot_.joints()[wrist];
      return end(true);
    }
    if (past(limitAngle)) {
      wristHold_ = robot_.joints()[wrist];
      return end(false, format("the wrist reached its limit (%.2f rad) before the current passed %.2f A", limitAngle, threshold));
    }
    if (timedOut(start, timeout, why)) return end(false, why);
    model::JointVector qdot = robot_.servo().jointVelocity(robot_.joints(), hold, robot_.joints()[wrist]);
    qdot[wrist] = velocity;
    tick(qdot);
  }
}

}  // namespace panelsim::mission
