#pragma once
// The referee judges each task from the truth, which the robot never sees: the valve turned open
// and back to closed within tolerance; the connector out of its socket and then seated; no arm
// link touching the panel, a panel obstacle, the socket, the vehicle's hull or another arm link
// (the pairs the planner checks), and none but the gripper's (jaws, palm) touching a device; no
// joint past its limit; and, at each waypoint the robot says it reached, how far the end-effector
// really is from where the robot believes it is and from the true target.
#include <string>
#include <vector>

#include "model/true_state.hpp"
#include "model/world.hpp"

namespace panelsim::sim {

// End-effector error at a waypoint the robot said it reached (m, base frame).
struct WaypointError {
  std::string task;
  std::string waypoint;
  double time = 0.0;           // s, when the robot said it was there
  double believedError = 0.0;  // |true − believed| end-effector position
  double targetError = 0.0;    // |true end-effector − true target|
};

// An arm contact the referee saw start (a link on the panel, an obstacle, the socket or a device
// it was not handling): when, which pair, and where (world).
struct Contact {
  double time = 0.0;
  std::string pair;  // "part3–panel"
  core::Vec3 wPoint = core::Vec3::Zero();
};

struct Verdict {
  bool success = false;
  std::string reason;  // why not, when not
  // Hot-stab: the largest push the socket took back along its axis in the task (N), the probe's
  // insertion resistance (friction, detent, the bore's walls when it jams, the seat's stop).
  double peakInsertionForce = 0.0;
  // The task failed on an arm contact (the reason names the pair and the time): what went wrong
  // first, before whatever the robot then failed to do.
  bool contact = false;
};

class Referee {
 public:
  explicit Referee(std::shared_ptr<const model::World> world);

  void beginTask(model::Task task);
  // Every control tick.
  void observe(const model::TrueState& truth);
  // The robot reports a waypoint; `believed` is its end-effector position in its base frame.
  void waypoint(model::Task task, const std::string& name, const core::Vec3& believed, const model::TrueState& truth);
  Verdict endTask(model::Task task, const model::TrueState& truth);

  const std::vector<WaypointError>& waypointErrors() const { return errors_; }
  // Every contact that began, over the whole trial (a contact held over ticks counts once).
  const std::vector<Contact>& contacts() const { return contacts_; }

 private:
  Verdict judge(model::Task task, const model::TrueState& truth) const;

  std::shared_ptr<const model::World> world_;
  model::Task task_ = model::Task::Valve;
  double maxValveAngle_ = 0.0;
  double peakInsertionForce_ = 0.0;
  bool connectorWasOut_ = false;
  std::string violation_;  // the first contact, limit or fault seen in this task
  bool contactViolation_ = false;  // and it was a contact
  std::vector<WaypointError> errors_;
  std::vector<Contact> contacts_;
  std::string touching_;  // the pair in contact at the last tick, "" when none
};

// The true end-effector position in the true arm base frame.
core::Vec3 trueEndEffector(const model::World& world, const model::TrueState& truth);

}  // namespace panelsim::sim
