#pragma once
// The clock of a trial: physics at its rate, the encoders and joint currents every control tick,
// each camera at its own rate, and the robot's controller at the control rate. It is the robot's
// RobotPort (measurements in, commands out, nothing of the truth) and, for the trial harness, the
// owner of the truth and of the referee.
//
//   Simulation sim(world, seed);
//   sim.placeArm(task);                       // the first task's initial posture, before stepping
//   sim.beginTask(task);   ... the mission drives sim as a RobotPort ...   sim.endTask(task);
#include <cstdint>
#include <memory>
#include <vector>

#include "physics/physics_world.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/joint_sensors.hpp"
#include "sim/physics_visibility.hpp"
#include "sim/referee.hpp"
#include "sim/robot_port.hpp"
#include "sim/timeseries.hpp"

namespace panelsim::sim {

class Simulation : public RobotPort {
 public:
  // `record`: keep a TimeseriesRow per tick (for `panelsim run`; studies leave it off).
  Simulation(std::shared_ptr<const model::World> world, std::uint64_t seed, bool record = false);

  // RobotPort: what the robot's software sees.
  const model::Measurements& measurements() const override { return measurements_; }
  void command(const model::Commands& commands) override;
  void tick() override;
  double time() const override { return physics_.state().time; }
  double controlPeriod() const override { return stepsPerTick_ * physics_.timeStep(); }
  void setObjectDetection(bool on) override { objectDetection_ = on; }
  void report(const Telemetry& telemetry) override;
  void waypointReached(const std::string& task, const std::string& waypoint, const core::Vec3& believedPosition) override;

  // The trial harness's side (never handed to the robot).
  void placeArm(model::Task task);  // the task's initial posture; only before the first tick
  void beginTask(model::Task task) { referee_.beginTask(task); }
  Verdict endTask(model::Task task) { return referee_.endTask(task, physics_.state()); }
  const model::TrueState& truth() const { return physics_.state(); }
  const sensing::Visibility& visibility() const { return visibility_; }  // occlusion by the physics bodies
  const Referee& referee() const { return referee_; }
  const std::vector<TimeseriesRow>& timeseries() const { return rows_; }
  const model::World& world() const { return *world_; }

 private:
  void sense();

  std::shared_ptr<const model::World> world_;
  physics::PhysicsWorld physics_;
  PhysicsVisibility visibility_;
  sensing::JointSensors jointSensors_;
  std::vector<std::unique_ptr<sensing::CameraSensor>> cameras_;
  std::vector<double> nextFrame_;  // s, per camera
  int stepsPerTick_ = 1;
  bool objectDetection_ = false;
  model::Measurements measurements_;
  Referee referee_;
  bool record_;
  Telemetry lastTelemetry_;
  std::vector<TimeseriesRow> rows_;
};

}  // namespace panelsim::sim
