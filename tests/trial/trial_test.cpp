// The steppable trial (trial::Trial): stepped tick by tick it is the trial runIntervention runs,
// number for number; runUntil lands on the first tick at or after its time; stepping after the
// end does nothing; the measurements it shows are the sensors', not the truth; a user's own servo
// drives the arm in place of the Cartesian one. Each valve trial is about 25 s of simulated time.
#include "trial/trial.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "control/cartesian_controller.hpp"
#include "trial/intervention.hpp"

using namespace panelsim;

namespace {

std::shared_ptr<const model::World> tank(const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / "tank.yaml", PANELSIM_SOURCE_DIR, overrides);
}

const std::vector<model::Task> kValve{model::Task::Valve};

trial::InterventionOptions recorded() {
  trial::InterventionOptions o;
  o.record = true;
  return o;
}

// Field for field, exactly: the same seed must give the same numbers.
void expectSameTrial(const trial::TrialResult& a, const trial::TrialResult& b) {
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].success, b.tasks[i].success);
    EXPECT_EQ(a.tasks[i].failedPhase, b.tasks[i].failedPhase);
    EXPECT_EQ(a.tasks[i].duration, b.tasks[i].duration);
  }
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t i = 0; i < a.phases.size(); ++i) {
    EXPECT_EQ(a.phases[i].name, b.phases[i].name);
    EXPECT_EQ(a.phases[i].start, b.phases[i].start);
    EXPECT_EQ(a.phases[i].end, b.phases[i].end);
    EXPECT_EQ(a.phases[i].ok, b.phases[i].ok);
  }
  ASSERT_EQ(a.waypointErrors.size(), b.waypointErrors.size());
  for (std::size_t i = 0; i < a.waypointErrors.size(); ++i) {
    EXPECT_EQ(a.waypointErrors[i].believedError, b.waypointErrors[i].believedError);
    EXPECT_EQ(a.waypointErrors[i].targetError, b.waypointErrors[i].targetError);
  }
  EXPECT_EQ(a.simulatedTime, b.simulatedTime);
}

void expectSameTimeseries(const std::vector<sim::TimeseriesRow>& a, const std::vector<sim::TimeseriesRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].time, b[i].time) << "row " << i;
    ASSERT_EQ(a[i].robot.phase, b[i].robot.phase) << "row " << i;
    ASSERT_EQ(a[i].trueJoints, b[i].trueJoints) << "row " << i;
    ASSERT_EQ(a[i].robot.estimatedJoints, b[i].robot.estimatedJoints) << "row " << i;
    ASSERT_EQ(a[i].robot.commands.jointVelocity, b[i].robot.commands.jointVelocity) << "row " << i;
    ASSERT_EQ(a[i].valveAngle, b[i].valveAngle) << "row " << i;
  }
}

model::JointVector preferredPosture(const model::RobotModel& robot) {
  const std::vector<double>& p = robot.controller.preferredPosture;
  model::JointVector q(static_cast<int>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) q[static_cast<int>(i)] = p[i];
  return q;
}

// The Cartesian servo behind the ArmServo interface, counting its calls.
struct CountingServo : control::ArmServo {
  explicit CountingServo(const model::RobotModel& robot)
      : cartesian(robot.arm, control::CartesianGains::of(robot.controller), preferredPosture(robot)) {}
  model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3& target, double wristRoll) const override {
    ++calls;
    return cartesian.jointVelocity(q, target, wristRoll);
  }
  control::CartesianController cartesian;
  mutable std::atomic<int> calls{0};
};

}  // namespace

TEST(Trial, SteppedToItsEndItIsTheTrialRunInterventionRuns) {
  const auto world = tank();
  const trial::Intervention whole = trial::runIntervention(world, kValve, 1, recorded());
  ASSERT_TRUE(whole.result.success());

  trial::Trial stepped(world, kValve, 1, recorded());
  int ticks = 0;
  double previous = stepped.time();
  while (stepped.step()) {
    ++ticks;
    ASSERT_NEAR(stepped.time() - previous, stepped.controlPeriod(), 1e-9) << "a step is one control tick";
    previous = stepped.time();
  }
  EXPECT_TRUE(stepped.done());
  EXPECT_NEAR(ticks * stepped.controlPeriod(), whole.result.simulatedTime, 1e-6);
  expectSameTrial(whole.result, stepped.result());
  expectSameTimeseries(whole.timeseries, stepped.timeseries());

  // And stepped in uneven strides: runUntil, single steps, then the rest.
  trial::Trial strides(world, kValve, 1, recorded());
  strides.runUntil(3.3);
  for (int i = 0; i < 7; ++i) strides.step();
  strides.runUntil(11.0);
  strides.run();
  expectSameTrial(whole.result, strides.result());
  expectSameTimeseries(whole.timeseries, strides.timeseries());
}

TEST(Trial, RunUntilLandsOnTheFirstTickAtOrAfterItsTime) {
  trial::Trial t(tank(), kValve, 1);
  const double period = t.controlPeriod();
  ASSERT_GT(period, 0.0);
  t.runUntil(1.234);
  EXPECT_GE(t.time(), 1.234);
  EXPECT_LT(t.time() - period, 1.234);
  // On a tick: there exactly.
  t.runUntil(2.0);
  EXPECT_NEAR(t.time(), 2.0, 1e-9);
  // Not later than now: nothing.
  t.runUntil(1.5);
  EXPECT_NEAR(t.time(), 2.0, 1e-9);
  EXPECT_FALSE(t.done());
  // The phase log so far: the robot is past its first phases, the last one still running.
  ASSERT_FALSE(t.phases().empty());
  EXPECT_EQ(t.phases().front().name, "initialise");
  EXPECT_TRUE(t.result().tasks.empty()) << "no task has ended yet";
}

TEST(Trial, StepAfterTheEndDoesNothing) {
  trial::Trial t(tank(), kValve, 1);
  const trial::TrialResult& r = t.run();
  ASSERT_TRUE(t.done());
  ASSERT_EQ(r.tasks.size(), 1u);
  const double end = t.time();
  const std::size_t phases = t.phases().size();
  EXPECT_FALSE(t.step());
  t.runUntil(end + 10.0);
  t.run();
  EXPECT_EQ(t.time(), end);
  EXPECT_EQ(t.phases().size(), phases);
  EXPECT_EQ(t.result().tasks.size(), 1u);
}

TEST(Trial, TheMeasurementsAreTheSensorsNotTheTruth) {
  // Every encoder reads 5° over its joint from the start: what the trial shows as the robot's
  // measurements must carry it, the truth must not.
  trial::Trial t(tank({{"arm.encoders.offset", "5deg"}}), kValve, 1);
  const double offset = 5.0 * M_PI / 180.0;
  bool sawFrame = false;
  for (int i = 0; i < 60 && t.step(); ++i) {
    const model::Measurements& m = t.measurements();
    const model::TrueState& truth = t.truth();
    EXPECT_NEAR(m.time, truth.time, 1e-9);
    ASSERT_EQ(m.encoders.size(), truth.q.size());
    for (int j = 0; j < m.encoders.size(); ++j) {
      EXPECT_NEAR(m.encoders[j] - truth.q[j], offset, 0.01) << "joint " << j << " at tick " << i;
    }
    sawFrame = sawFrame || m.newFrame;
    // The commands are the robot's, in force over the tick just simulated.
    EXPECT_EQ(t.commands().jointVelocity.size(), truth.q.size());
  }
  EXPECT_TRUE(sawFrame) << "a camera frame comes in within 1.2 s";
}

TEST(Trial, AUsersOwnServoDrivesTheArm) {
  const auto world = tank();
  const trial::Intervention cartesian = trial::runIntervention(world, kValve, 1);
  // The Cartesian servo passed in as the user's: the same trial, and it was the one called.
  auto servo = std::make_shared<CountingServo>(*world->robot);
  trial::InterventionOptions options;
  options.servo = servo;
  trial::Trial own(world, kValve, 1, options);
  own.run();
  EXPECT_GT(servo->calls.load(), 100);
  expectSameTrial(cartesian.result, own.result());

  // A servo that never moves, on the direct approach (no planned path to bring the hand near the
  // first waypoint): that waypoint is never reached, as the phase log says.
  struct Still : control::ArmServo {
    model::JointVector jointVelocity(const model::JointVector& q, const core::Vec3&, double) const override { return model::JointVector::Zero(q.size()); }
  };
  options.servo = std::make_shared<Still>();
  trial::Trial still(tank({{"controller.approach", "direct"}}), kValve, 1, options);
  const trial::TrialResult& r = still.run();
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_FALSE(r.tasks[0].success);
  EXPECT_EQ(r.tasks[0].failedPhase, "reach_pre_manipulation");
}

TEST(Trial, AServoOfTheWrongSizeIsAClearError) {
  struct Wrong : control::ArmServo {
    model::JointVector jointVelocity(const model::JointVector&, const core::Vec3&, double) const override { return model::JointVector::Zero(2); }
  };
  trial::InterventionOptions options;
  options.servo = std::make_shared<Wrong>();
  trial::Trial t(tank(), kValve, 1, options);
  try {
    t.run();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the arm servo gave 2 joint velocities for an arm of 4 joints");
  }
  EXPECT_TRUE(t.done());
  EXPECT_FALSE(t.step());
}

TEST(Trial, ATrialDroppedMidwayStopsItsRobot) {
  auto t = std::make_unique<trial::Trial>(tank(), kValve, 1);
  t->runUntil(4.0);
  t.reset();  // returns: the robot's thread unwound where it waited
  SUCCEED();
}

TEST(Trial, ATrialNeedsATask) {
  EXPECT_THROW(trial::Trial(tank(), {}, 1), std::invalid_argument);
}
