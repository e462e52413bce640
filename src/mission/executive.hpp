#pragma once
// The steps the procedures are made of, each a named phase with a start, an end and an outcome.
// A step ticks the robot until its goal is met or its timeout passes; every tick it reads the
// measurements, updates the robot's control stack, commands the arm and reports its telemetry.
// A step done without a tick (planning, stopping the object service, a waypoint already reached)
// reports once at its instant, so that every phase appears in the trial's timeseries.
// A failed step ends its task (the procedures stop at the first failure, as the flow chart does).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mission/object_belief.hpp"
#include "mission/phase_record.hpp"
#include "mission/robot_controller.hpp"
#include "sim/robot_port.hpp"

namespace panelsim::mission {

class Executive {
 public:
  // `onPhase` (optional) hears of every phase as it ends: progress for the user.
  Executive(sim::RobotPort& port, RobotController& robot, const model::RobotModel& robotModel, double timeLimit,
            std::function<void(const PhaseRecord&)> onPhase = {});

  void beginTask(model::Task task);
  const std::vector<PhaseRecord>& phases() const { return phases_; }
  // The first failed phase of the current task, if any.
  const PhaseRecord* failure() const;

  // --- steps ---
  // Waits for a detection of the gripper marker and calibrates bMc with it.
  bool initialiseVisualController();
  // Starts the object service and averages its estimates over controller.locate_time of frames:
  // bMo. With controller.track_object, each later estimate replaces it until the service stops.
  bool locateObject(const std::string& phase);
  void stopObjectService();
  // A step that takes no simulated time (planning runs between ticks): recorded as a phase.
  bool recordInstant(const std::string& phase, bool ok, const std::string& reason = "");
  // The Cartesian servo to a waypoint of the task (its offset along the believed object z).
  // `stallExit`: also done when the end-effector stops advancing for a second (pushing the
  // connector home against its seat).
  bool reachWaypoint(const std::string& phase, const std::string& waypoint, double tolerance, bool stallExit = false);
  // Joint-space motion through a path of believed joints (an OMPL approach), then done.
  bool followPath(const std::string& phase, const std::vector<model::JointVector>& path);
  // Joint-space motion to a posture (the next task's initial posture).
  bool moveToPosture(const std::string& phase, const model::JointVector& q);
  // Commands the gripper (0 closed … 1 open) and waits until the jaw stops moving.
  bool moveGripper(const std::string& phase, double command);
  // Turns the wrist at `velocity` until the wrist current passes the threshold (current mode) or
  // the wrist has turned to `stopAngle` (position mode), holding the end-effector in place.
  // Reaching `limitAngle` first is a failure.
  bool turnWrist(const std::string& phase, double velocity, bool byCurrent, double stopAngle, double limitAngle);

  // The world stopped under the running phase (sim::WorldStopped): that phase fails with the
  // reason, and nothing more is commanded.
  void abort(const std::string& reason);

  const core::Pose& believedObject() const { return bMo_; }
  // The last object located, in this task or an earlier one, with its task: what places the scene
  // the robot believes in between tasks. Empty before the first.
  struct Located {
    model::Task task;
    core::Pose bMo;
  };
  const std::optional<Located>& lastLocated() const { return lastLocated_; }
  // Every belief of an object's pose the robot acted on, in order.
  const std::vector<ObjectBelief>& objectBeliefs() const { return beliefs_; }
  model::Task task() const { return task_; }
  std::string taskName() const { return model::taskName(task_); }

 private:
  // Ticks once with the given joint velocities and gripper command.
  void tick(const model::JointVector& qdot);
  // The robot's log for this tick, with the commands in force.
  sim::Telemetry telemetry(const model::Commands& commands) const;
  bool begin(const std::string& phase);
  bool end(bool ok, const std::string& reason = "");
  bool timedOut(double start, double timeout, std::string& reason) const;
  core::Vec3 waypoint(const std::string& name) const;

  sim::RobotPort& port_;
  RobotController& robot_;
  const model::RobotModel& model_;
  double timeLimit_;
  std::function<void(const PhaseRecord&)> onPhase_;
  model::Task task_ = model::Task::Valve;
  std::string phase_;
  double gripper_ = 0.0;   // the gripper command held between steps
  double wristHold_ = 0.0; // the wrist angle the Cartesian servo holds
  core::Pose bMo_ = core::Pose::Identity();
  bool located_ = false;                 // bMo_ holds this task's located object
  std::optional<Located> lastLocated_;
  std::optional<core::Vec3> target_;     // the waypoint being servoed to
  double lastEstimate_ = -1.0;  // s: time of the estimate bMo_ comes from (-1: not tracking one)
  std::vector<ObjectBelief> beliefs_;
  model::Commands lastCommands_;  // the commands of the last tick, still in force
  bool phaseReported_ = false;    // the current phase has a telemetry row
  std::vector<PhaseRecord> phases_;
  std::size_t taskStart_ = 0;
};

}  // namespace panelsim::mission
