#pragma once
// One trial of the intervention that its caller steps: the world's truth simulated from the trial
// seed (sim), the robot running the procedures of the given tasks in order on its own model of the
// world (mission), the referee's verdict on each task. The one place where the truth and the robot
// meet: it hands the robot world.robot and a RobotPort, nothing else.
//
//   trial::Trial trial(world, {model::Task::Valve}, seed);
//   while (trial.step()) use(trial.time(), trial.measurements(), trial.commands(), trial.truth());
//   trial.result().success();
//
// The robot's software runs the paper's flow chart as straight-line code (mission::Executive), so
// it runs on a thread of its own, in lockstep with the caller: exactly one of the two runs at any
// time, handing over at the robot port's tick. Between calls the robot waits inside its tick, just
// after the world moved, with the tick's measurements in. The numbers are those of one thread:
// the same seed gives the same trial however it is stepped (runIntervention is run() over it).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "control/arm_servo.hpp"
#include "model/messages.hpp"
#include "model/true_state.hpp"
#include "model/world.hpp"
#include "sim/timeseries.hpp"
#include "trial/trial_result.hpp"

namespace panelsim::sim {
class Simulation;
}

namespace panelsim::trial {

struct InterventionOptions {
  double timeLimit = 600.0;  // s of simulated time for the whole trial
  bool record = false;       // keep the per-tick timeseries
  std::function<void(const mission::PhaseRecord&)> onPhase;  // progress (called on the robot's thread)
  // The user's own servo in place of the robot's Cartesian one (examples/own_controller); null:
  // the Cartesian servo. It runs on the robot's thread and sees the robot's belief only.
  std::shared_ptr<const control::ArmServo> servo;
  // The harness's look at the world as the trial ends (`panelsim render --at` renders it).
  std::function<void(const sim::Simulation&)> atEnd;
};

struct Intervention {
  TrialResult result;
  std::vector<sim::TimeseriesRow> timeseries;  // when recorded
};

class Trial {
 public:
  // Builds the world and places the arm in the first task's initial posture: time 0, the sensors
  // read once, nothing commanded yet. Bad input (rates that do not divide) throws core::InputError.
  // At least one task (std::invalid_argument otherwise). options.atEnd is runIntervention's alone.
  Trial(const std::shared_ptr<const model::World>& world, std::vector<model::Task> tasks, std::uint64_t seed,
        const InterventionOptions& options = {});
  // A trial dropped before its end stops its robot where it waits.
  ~Trial();
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  // One control tick: the robot reads the measurements, commands, and the world moves one control
  // period (steps that take no time, like planning, happen inside it). Returns true when the world
  // moved; false when the trial ended instead (its last phase and the referee's verdicts are then
  // in result()). After the end it does nothing and returns false. An exception inside the trial
  // (not a recorded failure: a bug or bad input) comes out of the call that ran into it.
  bool step();
  // Steps until the first tick at or after `t` (s, within 1 ns), or the end; nothing when t <= time().
  void runUntil(double t);
  // Steps to the end and returns the result.
  const TrialResult& run();

  bool done() const { return done_; }
  double time() const;           // s of simulated time
  double controlPeriod() const;  // s: one step
  // What the robot port gave the robot at the last tick: the sensors' readings (no truth in them),
  // and the commands that were in force over the period just simulated.
  const model::Measurements& measurements() const;
  const model::Commands& commands() const;
  // The world as it really is, for analysis (the robot never sees it).
  const model::TrueState& truth() const;
  // The phases so far, the last one still running unless done().
  const std::vector<PhaseRecord>& phases() const;
  // The outcome: the tasks ended so far; complete once done().
  const TrialResult& result() const;
  const std::vector<sim::TimeseriesRow>& timeseries() const;  // recorded ticks (options.record)
  const sim::Simulation& simulation() const;  // the harness's view (what `panelsim render --at` renders)

 private:
  struct Robot;
  // Lets the robot run until it has ticked at or past `until`, or the trial ended.
  void resume(double until);
  void runRobot();  // the robot thread's body: the tasks' procedures, then the result

  std::vector<model::Task> tasks_;
  std::uint64_t seed_;
  std::unique_ptr<Robot> robot_;
  TrialResult result_;  // written by the robot's thread while it has the turn
  bool done_ = false;
};

}  // namespace panelsim::trial
