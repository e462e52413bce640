#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "model/kinematics.hpp"

namespace panelsim::sim {

Simulation::Simulation(std::shared_ptr<const model::World> world, std::uint64_t seed, bool record)
    : world_(world), physics_(world, seed), visibility_(physics_), jointSensors_(world, seed), referee_(world), record_(record) {
  const double ratio = world_->spec.rates.physicsHz / world_->spec.rates.controlHz;
  stepsPerTick_ = std::max(1, static_cast<int>(std::lround(ratio)));
  if (std::abs(ratio - stepsPerTick_) > 1e-9) {
    throw core::InputError({world_->spec.source.string(), 0}, "rates.control_hz",
                           "must divide rates.physics_hz (a whole number of physics steps per control tick)");
  }
  for (std::size_t i = 0; i < world_->spec.cameras.size(); ++i) {
    // Each camera its own noise streams, derived from the trial seed and its name.
    cameras_.push_back(std::make_unique<sensing::CameraSensor>(world_, world_->spec.cameras[i].name, seed));
    nextFrame_.push_back(0.0);
  }
  measurements_.encoders = model::JointVector::Zero(world_->arm.dof());
  measurements_.currents = model::JointVector::Zero(world_->arm.dof());
  sense();
}

void Simulation::placeArm(model::Task task) {
  physics_.placeArm(world_->initialArmPosture(task), world_->initialJaw(task));
  for (double& t : nextFrame_) t = 0.0;
  sense();
}

void Simulation::command(const model::Commands& commands) { physics_.setCommands(commands); }

void Simulation::tick() {
  physics_.step(stepsPerTick_);
  // A faulted world stops moving; the trial ends here with the reason rather than waiting on a
  // clock that no longer runs.
  if (!physics_.state().fault.empty()) {
    throw WorldStopped("physics fault at t = " + std::to_string(physics_.state().time) + " s: " + physics_.state().fault);
  }
  sense();
  referee_.observe(physics_.state());
}

void Simulation::sense() {
  const model::TrueState& truth = physics_.state();
  jointSensors_.measure(truth, measurements_);
  measurements_.newFrame = false;
  measurements_.detections.clear();
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    if (truth.time + 1e-9 < nextFrame_[i]) continue;
    nextFrame_[i] += 1.0 / world_->spec.cameras[i].rateHz;
    std::vector<model::MarkerDetection> seen = cameras_[i]->observe(truth, &visibility_);
    measurements_.newFrame = true;
    measurements_.camera = world_->spec.cameras[i].name;
    for (auto& d : seen) {
      // The object detector runs only when the robot asked for it.
      const auto marker = std::find_if(world_->spec.markers.begin(), world_->spec.markers.end(), [&](const auto& k) { return k.name == d.marker; });
      if (marker != world_->spec.markers.end() && !marker->object.empty() && !objectDetection_) continue;
      measurements_.detections.push_back(std::move(d));
    }
  }
}

void Simulation::report(const Telemetry& telemetry) {
  lastTelemetry_ = telemetry;
  if (!record_) return;
  const model::TrueState& truth = physics_.state();
  TimeseriesRow row;
  row.time = truth.time;
  row.robot = telemetry;
  row.trueJoints = truth.q;
  row.trueJaw = truth.jaw;
  row.wristCurrent = measurements_.currents[world_->arm.dof() - 1];
  if (telemetry.estimatedJoints.size() == world_->arm.dof()) {
    row.eeError = (trueEndEffector(*world_, truth) - model::tipPose(world_->arm, telemetry.estimatedJoints).translation()).norm();
  }
  row.baseDisplacement = truth.baseDisplacement;
  row.wMa = truth.wMa;
  row.wMh = truth.wMh;
  row.waterVelocity = truth.currentVelocity;
  row.valveAngle = truth.valveAngle;
  row.connectorDepth = truth.connectorDepth;
  row.insertionForce = truth.insertionForce;
  row.grasp = truth.grasp;
  // A frame's detections count once: on the first row at its instant (a phase that took no time
  // shares the instant with the next phase's first tick).
  const bool sameInstant = !rows_.empty() && rows_.back().time == truth.time;
  row.detections = measurements_.newFrame && !sameInstant ? static_cast<int>(measurements_.detections.size()) : 0;
  rows_.push_back(std::move(row));
}

void Simulation::waypointReached(const std::string& task, const std::string& waypoint, const core::Vec3& believedPosition) {
  referee_.waypoint(task == "valve" ? model::Task::Valve : model::Task::HotStab, waypoint, believedPosition, physics_.state());
}

}  // namespace panelsim::sim
