#pragma once
// What the mission talks to: the robot as its software sees it. Measurements come in, commands go
// out, one control tick at a time; the robot's own log (its phase and its belief) goes out too,
// so the sim can record it beside the truth. Nothing here exposes the truth (../shared/DESIGN.md:
// the robot never reads it).
#include <optional>
#include <stdexcept>
#include <string>

#include "model/messages.hpp"

namespace panelsim::sim {

// Thrown by tick() when the world can no longer move (the physics diverged): the trial ends there,
// recorded as a failure of the phase that was running, with this reason.
struct WorldStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the robot believes and is doing at a tick, for the logs and the referee's waypoint errors.
struct Telemetry {
  std::string task;               // "valve", "hotstab"
  std::string phase;              // the step of the procedure
  model::JointVector estimatedJoints;  // the robot's belief of its arm joints (rad)
  model::Commands commands;       // what it commanded this tick
  double estimatedJaw = 0.0;      // the jaw opening it reads (rad)
  std::optional<core::Pose> bMo;  // where it believes the task's object is (base frame), once located
  std::optional<core::Vec3> target;  // the waypoint it is servoing to (base frame), while it does
};

class RobotPort {
 public:
  virtual ~RobotPort() = default;
  // The sensors' readings at the current tick: encoders and currents always, marker detections
  // when a camera frame came in.
  virtual const model::Measurements& measurements() const = 0;
  // The commands for the next control period.
  virtual void command(const model::Commands& commands) = 0;
  // Advances simulated time by one control period; may throw WorldStopped.
  virtual void tick() = 0;
  virtual double time() const = 0;
  virtual double controlPeriod() const = 0;
  // The object detector (the markers beside the devices) runs only while on; the gripper marker
  // is always looked for. The paper stops it before the manipulation waypoint, where the arm
  // covers the object and would make it see wrong poses.
  virtual void setObjectDetection(bool on) = 0;
  // The robot's log at this tick.
  virtual void report(const Telemetry& telemetry) = 0;
  // The robot says it reached a waypoint with its end-effector at `believedPosition` (base frame).
  virtual void waypointReached(const std::string& task, const std::string& waypoint, const core::Vec3& believedPosition) = 0;
};

}  // namespace panelsim::sim
