#include "trial/trial.hpp"

#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mission/procedures.hpp"
#include "sim/simulation.hpp"

namespace panelsim::trial {
namespace {

// Thrown on the robot's thread where it waits when the trial is dropped before its end: unwinds
// the procedures (nothing catches it but the thread's body).
struct Dropped {};

// A tick lands "at" t within this (simulated time is a count of physics steps times their length).
constexpr double kTimeSlack = 1e-9;

}  // namespace

// The robot's side of the trial: the simulation behind the robot port, the robot's control stack
// and executive, and the hand-over between the caller's thread and the robot's.
struct Trial::Robot final : sim::RobotPort {
  Robot(const std::shared_ptr<const model::World>& world, model::Task first, std::uint64_t seed, const InterventionOptions& options)
      : sim(world, seed, options.record), belief(world->robot) {
    sim.placeArm(first);
    commands.jointVelocity = model::JointVector::Zero(world->arm.dof());
    // The robot gets its own model of the world and this port, never the truth.
    controller = std::make_unique<mission::RobotController>(belief, options.servo);
    executive = std::make_unique<mission::Executive>(*this, *controller, *belief, options.timeLimit, options.onPhase);
    // The collision geometry is built only when an approach is planned.
    if (belief->controller.approach == model::ApproachMode::Planned) collisions = std::make_shared<planning::CollisionModel>(belief);
  }

  // RobotPort: the simulation's, keeping the commands for the caller and handing over after ticks.
  const model::Measurements& measurements() const override { return sim.measurements(); }
  void command(const model::Commands& c) override {
    commands = c;
    sim.command(c);
  }
  void tick() override {
    sim.tick();
    if (sim.time() + kTimeSlack >= until) handOver();
  }
  double time() const override { return sim.time(); }
  double controlPeriod() const override { return sim.controlPeriod(); }
  void setObjectDetection(bool on) override { sim.setObjectDetection(on); }
  void report(const sim::Telemetry& telemetry) override { sim.report(telemetry); }
  void waypointReached(const std::string& task, const std::string& waypoint, const core::Vec3& believedPosition) override {
    sim.waypointReached(task, waypoint, believedPosition);
  }

  // On the robot's thread: gives the turn to the caller and waits for it back.
  void handOver() {
    std::unique_lock<std::mutex> lock(mutex);
    robotTurn = false;
    turnChanged.notify_all();
    turnChanged.wait(lock, [this] { return robotTurn; });
    if (dropped) throw Dropped{};
  }

  sim::Simulation sim;
  std::shared_ptr<const model::RobotModel> belief;
  std::unique_ptr<mission::RobotController> controller;
  std::unique_ptr<mission::Executive> executive;
  std::shared_ptr<const planning::CollisionModel> collisions;
  model::Commands commands;  // the last ones sent

  // The hand-over. `until` is written by the caller before it gives the robot the turn, and read
  // by the robot while it has it.
  std::mutex mutex;
  std::condition_variable turnChanged;
  bool robotTurn = false;
  bool dropped = false;
  bool finished = false;
  double until = 0.0;  // s: the robot hands over at its first tick at or after it
  std::exception_ptr error;
  std::thread thread;
};

Trial::Trial(const std::shared_ptr<const model::World>& world, std::vector<model::Task> tasks, std::uint64_t seed,
             const InterventionOptions& options)
    : tasks_(std::move(tasks)), seed_(seed) {
  if (tasks_.empty()) throw std::invalid_argument("a trial needs at least one task");
  result_.seed = seed_;
  robot_ = std::make_unique<Robot>(world, tasks_.front(), seed_, options);
}

Trial::~Trial() {
  if (!robot_->thread.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(robot_->mutex);
    robot_->dropped = true;
    robot_->robotTurn = true;
  }
  robot_->turnChanged.notify_all();
  robot_->thread.join();
}

bool Trial::step() {
  resume(-HUGE_VAL);
  return !done_;
}

void Trial::runUntil(double t) {
  if (t > time() + kTimeSlack) resume(t);
}

const TrialResult& Trial::run() {
  resume(HUGE_VAL);
  return result_;
}

void Trial::resume(double until) {
  if (done_) return;
  Robot& r = *robot_;
  {
    std::unique_lock<std::mutex> lock(r.mutex);
    r.until = until;
    r.robotTurn = true;
    if (r.thread.joinable()) r.turnChanged.notify_all();
    else r.thread = std::thread([this] { runRobot(); });
    r.turnChanged.wait(lock, [&r] { return !r.robotTurn; });
  }
  if (!r.finished) return;
  r.thread.join();
  done_ = true;
  if (r.error) std::rethrow_exception(r.error);
}

void Trial::runRobot() {
  Robot& r = *robot_;
  try {
    mission::ProcedureContext context{*r.executive, *r.controller, *r.belief, r.collisions, seed_};
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const model::Task task = tasks_[i];
      const double start = r.sim.time();
      r.sim.beginTask(task);
      bool completed = false, stopped = false;
      try {
        completed = mission::runProcedure(task, i == 0, context);
      } catch (const sim::WorldStopped& e) {
        r.executive->abort(e.what());
        stopped = true;
      }
      const sim::Verdict verdict = r.sim.endTask(task);
      TaskOutcome outcome;
      outcome.task = model::taskName(task);
      outcome.duration = r.sim.time() - start;
      outcome.success = completed && verdict.success;
      outcome.peakInsertionForce = verdict.peakInsertionForce;
      if (const mission::PhaseRecord* failed = r.executive->failure()) {
        outcome.failedPhase = failed->name;
        // An arm contact came first: a waypoint the robot then could not reach (an arm held by the
        // bar it ran into) follows from it.
        outcome.reason = verdict.contact ? verdict.reason : failed->reason;
      } else if (!verdict.success) {
        outcome.failedPhase = "referee";
        outcome.reason = verdict.reason;
      }
      result_.tasks.push_back(outcome);
      if (stopped) break;  // the tasks after it cannot run in a stopped world
    }
    result_.phases = r.executive->phases();
    result_.objectBeliefs = r.executive->objectBeliefs();
    result_.waypointErrors = r.sim.referee().waypointErrors();
    result_.contacts = r.sim.referee().contacts();
    result_.simulatedTime = r.sim.time();
  } catch (const Dropped&) {
  } catch (...) {
    r.error = std::current_exception();
  }
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.finished = true;
  r.robotTurn = false;
  r.turnChanged.notify_all();
}

double Trial::time() const { return robot_->sim.time(); }
double Trial::controlPeriod() const { return robot_->sim.controlPeriod(); }
const model::Measurements& Trial::measurements() const { return robot_->sim.measurements(); }
const model::Commands& Trial::commands() const { return robot_->commands; }
const model::TrueState& Trial::truth() const { return robot_->sim.truth(); }
const std::vector<PhaseRecord>& Trial::phases() const { return robot_->executive->phases(); }
const TrialResult& Trial::result() const { return result_; }
const std::vector<sim::TimeseriesRow>& Trial::timeseries() const { return robot_->sim.timeseries(); }
const sim::Simulation& Trial::simulation() const { return robot_->sim; }

}  // namespace panelsim::trial
