// Whole trials of the intervention (runIntervention): the shipped worlds, encoder offsets with and
// without the visual kinematic controller, a valve out of reach, the phase records, determinism.
// Each trial simulates 20–50 s of a Bullet world: about 1–3 s of wall time.
#include "trial/intervention.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/ik.hpp"
#include "model/world.hpp"

using namespace panelsim;

namespace {

std::filesystem::path worldFile(const std::string& name) { return std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / (name + ".yaml"); }

std::shared_ptr<const model::World> loadWorld(const std::string& name, const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(worldFile(name), PANELSIM_SOURCE_DIR, overrides);
}

const std::vector<model::Task> kValve{model::Task::Valve};
const std::vector<model::Task> kBoth{model::Task::Valve, model::Task::HotStab};

// The phases of the flow chart (procedures.hpp) with the default planned approach: the valve as
// the first task, the hot-stab after it.
const std::vector<std::string> kValvePhases{"initialise",         "locate_object", "plan_approach", "approach_path",
                                            "reach_pre_manipulation", "open_gripper", "stop_object_service", "reach_manipulation",
                                            "turn_right",         "turn_left",     "back_to_pre_manipulation"};
const std::vector<std::string> kHotstabPhasesAfterValve{"move_to_initial_posture", "locate_object", "plan_approach", "approach_path",
                                                        "reach_pre_manipulation",  "open_gripper",  "stop_object_service",
                                                        "reach_manipulation",      "close_gripper", "unplug",
                                                        "relocate_socket",         "stop_object_service", "plug",
                                                        "release",                 "back_to_pre_manipulation"};

trial::Intervention run(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                          bool record = false) {
  trial::InterventionOptions options;
  options.record = record;
  return trial::runIntervention(std::move(world), tasks, seed, options);
}

// What went wrong, for the failure messages.
std::string describe(const trial::TrialResult& r) {
  std::ostringstream s;
  s << "seed " << r.seed << ":";
  for (const auto& t : r.tasks) {
    s << " " << t.task << (t.success ? " succeeded" : " FAILED at " + t.failedPhase + ": " + t.reason) << ";";
  }
  return s.str();
}

std::vector<std::string> phaseNames(const trial::TrialResult& r, const std::string& task) {
  std::vector<std::string> names;
  for (const auto& p : r.phases)
    if (p.task == task) names.push_back(p.name);
  return names;
}

const mission::PhaseRecord* findPhase(const trial::TrialResult& r, const std::string& task, const std::string& name) {
  for (const auto& p : r.phases)
    if (p.task == task && p.name == name) return &p;
  return nullptr;
}

// The first error recorded at a waypoint of a task (pre_manipulation is also the way back).
const trial::WaypointError* waypointError(const trial::TrialResult& r, const std::string& task, const std::string& waypoint) {
  for (const auto& e : r.waypointErrors)
    if (e.task == task && e.waypoint == waypoint) return &e;
  return nullptr;
}

// Every phase has a start and an end, in order, without gaps or overlaps, within the trial.
void expectPhasesInOrder(const trial::TrialResult& r) {
  ASSERT_FALSE(r.phases.empty());
  EXPECT_DOUBLE_EQ(r.phases.front().start, 0.0);
  for (std::size_t i = 0; i < r.phases.size(); ++i) {
    const auto& p = r.phases[i];
    EXPECT_LE(p.start, p.end) << p.task << " " << p.name;
    if (i > 0) {
      // A failed phase stops the arm with one more tick before the next task begins.
      EXPECT_NEAR(p.start, r.phases[i - 1].end, 0.021) << p.task << " " << p.name << " after " << r.phases[i - 1].name;
    }
  }
  EXPECT_LE(r.phases.back().end, r.simulatedTime + 1e-9);
}

struct WorldSeed {
  const char* world;
  std::uint64_t seed;
};
void PrintTo(const WorldSeed& w, std::ostream* os) { *os << w.world << " seed " << w.seed; }
std::string worldSeedName(const ::testing::TestParamInfo<WorldSeed>& info) {
  return std::string(info.param.world) + "_seed" + std::to_string(info.param.seed);
}

// ---------------------------------------------------------------------------------------------
// Both tasks, a few seeds: the tank, the panel misaligned, the docked base rocked by a wrench and
// pushed by a harbour current. On each the straight joint move to the hot-stab's initial posture
// is free, so it is made unplanned (tank_obstacle's is not: TheMoveBetweenTasksIsPlannedRoundTheBar).
// (On the docked base a seed can fail: harbour seed 2
// does, the connector arriving outside the socket's funnel as the base sways. The currents study
// measures how often.)

class BothTasksIn : public ::testing::TestWithParam<WorldSeed> {};

TEST_P(BothTasksIn, BothTasksSucceedThroughEveryPhase) {
  const trial::Intervention out = run(loadWorld(GetParam().world), kBoth, GetParam().seed);
  const trial::TrialResult& r = out.result;
  EXPECT_EQ(r.seed, GetParam().seed);
  ASSERT_EQ(r.tasks.size(), 2u);
  EXPECT_EQ(r.tasks[0].task, "valve");
  EXPECT_EQ(r.tasks[1].task, "hotstab");
  EXPECT_TRUE(r.success()) << describe(r);

  // Every phase of both procedures, each with its times, all done.
  EXPECT_EQ(phaseNames(r, "valve"), kValvePhases);
  EXPECT_EQ(phaseNames(r, "hotstab"), kHotstabPhasesAfterValve);
  for (const auto& p : r.phases) EXPECT_TRUE(p.ok) << p.task << " " << p.name << ": " << p.reason;
  expectPhasesInOrder(r);
  // The manipulations take time; the tasks add up to the trial.
  for (const char* phase : {"reach_manipulation", "turn_right", "turn_left"}) EXPECT_GT(findPhase(r, "valve", phase)->end - findPhase(r, "valve", phase)->start, 0.5) << phase;
  for (const char* phase : {"unplug", "plug"}) EXPECT_GT(findPhase(r, "hotstab", phase)->end - findPhase(r, "hotstab", phase)->start, 0.5) << phase;
  EXPECT_NEAR(r.tasks[0].duration + r.tasks[1].duration, r.simulatedTime, 1e-9);

  // The referee's errors at each waypoint, in the order they were reached.
  std::vector<std::string> waypoints;
  for (const auto& e : r.waypointErrors) waypoints.push_back(e.task + " " + e.waypoint);
  EXPECT_EQ(waypoints, (std::vector<std::string>{"valve pre_manipulation", "valve manipulation", "valve pre_manipulation",
                                                 "hotstab pre_manipulation", "hotstab manipulation", "hotstab unplug", "hotstab plug",
                                                 "hotstab pre_manipulation"}));
  // With the visual kinematic controller the robot knows where its hand is to well within the
  // waypoint tolerance, and its hand is on the object when it grasps: within the jaws' 3 cm span of
  // the grasp point on a docked base, where the panel also moves between the object's sighting and
  // the grasp and the jaws stop where the handle stops them (harbour seed 1: 25 mm, the estimate's
  // ~20 mm error along the approach), within 15 mm on a fixed one.
  for (const auto& e : r.waypointErrors) EXPECT_LT(e.believedError, 0.02) << e.task << " " << e.waypoint;
  const auto world = loadWorld(GetParam().world);
  const double onObject = world->spec.vehicle.mode == model::BaseMode::Docked ? 0.03 : 0.015;
  EXPECT_LT(waypointError(r, "valve", "manipulation")->targetError, onObject);
  EXPECT_LT(waypointError(r, "hotstab", "manipulation")->targetError, onObject);
}

INSTANTIATE_TEST_SUITE_P(Intervention, BothTasksIn,
                         ::testing::Values(WorldSeed{"tank", 1}, WorldSeed{"tank", 2}, WorldSeed{"tank", 3}, WorldSeed{"tank_misaligned", 1},
                                           WorldSeed{"tank_misaligned", 2}, WorldSeed{"tank_perturbed", 1},
                                           WorldSeed{"tank_perturbed", 2}, WorldSeed{"tank_perturbed", 5}, WorldSeed{"harbour", 1},
                                           WorldSeed{"harbour", 4}),
                         worldSeedName);

// ---------------------------------------------------------------------------------------------
// The valve alone on the docked base, more seeds.


class ValveIn : public ::testing::TestWithParam<WorldSeed> {};

TEST_P(ValveIn, TheValveIsOpenedAndClosed) {
  const trial::Intervention out = run(loadWorld(GetParam().world), kValve, GetParam().seed);
  const trial::TrialResult& r = out.result;
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_TRUE(r.tasks[0].success) << GetParam().world << " " << describe(r);
  EXPECT_EQ(phaseNames(r, "valve"), kValvePhases);
  expectPhasesInOrder(r);
  ASSERT_NE(waypointError(r, "valve", "manipulation"), nullptr);
  EXPECT_LT(waypointError(r, "valve", "manipulation")->believedError, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Intervention, ValveIn,
                         ::testing::Values(WorldSeed{"tank_perturbed", 1}, WorldSeed{"tank_perturbed", 2}, WorldSeed{"tank_perturbed", 3},
                                           WorldSeed{"harbour", 1}, WorldSeed{"harbour", 2}, WorldSeed{"harbour", 3}),
                         worldSeedName);

// ---------------------------------------------------------------------------------------------
// Encoder offsets. The visual kinematic controller calibrates bMc from the encoders in the initial
// posture (at the first frame that shows the gripper marker, t = 0): an offset present then would
// be built into bMc and into every object estimate made with it, for the robot with and without
// the controller alike. The offsets therefore appear after the calibration (offset_time), as on a
// vehicle calibrated at the start and miscalibrated after.

constexpr double kOffsetTime = 0.5;  // s: after the calibration, while the object is located

std::vector<model::Override> offsets(bool vkc) {
  return {{"arm.encoders.offset", "5deg"}, {"arm.encoders.offset_time", std::to_string(kOffsetTime)},
          {"controller.visual_kinematic_controller", vkc ? "true" : "false"}};
}

TEST(Intervention, WithEncoderOffsetsTheVisualControllerSucceedsAndWithoutItTheErrorIsLarger) {
  const trial::Intervention with = run(loadWorld("tank", offsets(true)), kBoth, 1);
  const trial::Intervention without = run(loadWorld("tank", offsets(false)), kValve, 1);
  EXPECT_TRUE(with.result.success()) << describe(with.result);
  // The premise: calibrated before the offsets appeared.
  ASSERT_NE(findPhase(with.result, "valve", "initialise"), nullptr);
  EXPECT_LT(findPhase(with.result, "valve", "initialise")->end, kOffsetTime);
  ASSERT_NE(findPhase(without.result, "valve", "initialise"), nullptr);
  EXPECT_LT(findPhase(without.result, "valve", "initialise")->end, kOffsetTime);

  for (const auto& e : with.result.waypointErrors) EXPECT_LT(e.believedError, 0.02) << e.task << " " << e.waypoint;
  const trial::WaypointError* corrected = waypointError(with.result, "valve", "manipulation");
  const trial::WaypointError* uncorrected = waypointError(without.result, "valve", "manipulation");
  ASSERT_NE(corrected, nullptr);
  ASSERT_NE(uncorrected, nullptr) << "without the controller the robot never believed it reached the manipulation waypoint: "
                                  << describe(without.result);
  // 5° on each joint puts the hand centimetres from where the encoders say it is.
  EXPECT_GT(uncorrected->believedError, corrected->believedError + 0.03)
      << "with the controller " << corrected->believedError << " m, without " << uncorrected->believedError << " m";
  // The paper's claim: with the controller the error is never larger than without it.
  for (const char* waypoint : {"pre_manipulation", "manipulation"}) {
    EXPECT_LE(waypointError(with.result, "valve", waypoint)->believedError, waypointError(without.result, "valve", waypoint)->believedError)
        << waypoint;
  }
}

// ---------------------------------------------------------------------------------------------
// The paper's flow as published: the socket located once, before manipulation.

TEST(Intervention, WithoutRelocationTheHotStabFollowsThePapersFlow) {
  const trial::Intervention out = run(loadWorld("tank", {{"controller.relocate_socket", "false"}}), kBoth, 1);
  const trial::TrialResult& r = out.result;
  EXPECT_TRUE(r.success()) << describe(r);
  std::vector<std::string> paper = kHotstabPhasesAfterValve;
  paper.erase(std::find(paper.begin(), paper.end(), "relocate_socket"), std::find(paper.begin(), paper.end(), "plug"));
  EXPECT_EQ(phaseNames(r, "hotstab"), paper);
}

// On the fixed tank the plug's push ends on a stall (its waypoint lies 1 cm past the seat): the arm
// holds the seated connector against the seat at its torque limits, so the peak insertion force is
// the arm's stall force through its Jacobian, ~460 N here, and halves with the torque limits.
TEST(Intervention, TheSeatedPlugsPeakForceIsTheArmsStallForceAndScalesWithItsTorqueLimits) {
  const std::vector<model::Task> hotstab{model::Task::HotStab};
  const auto peak = [&](const std::vector<model::Override>& overrides) {
    const trial::TrialResult r = run(loadWorld("tank", overrides), hotstab, 1).result;
    EXPECT_TRUE(r.success()) << describe(r);
    return r.tasks.at(0).peakInsertionForce;
  };
  const double full = peak({});
  const double half = peak({{"arm.torque_limit", "[30, 60, 40, 7.5]"}});
  EXPECT_GT(full, 300.0);
  EXPECT_NEAR(half / full, 0.5, 0.02) << full << " N with the URDF's limits, " << half << " N with half";
}

// The protective bar of tank_obstacle is a body of the physics: the straight (direct) approach
// runs into it and the referee fails the valve with the link and the bar; the planned approach
// goes round it and touches nothing (seed 1; results/approach/obstacle measures how often).
TEST(Intervention, ADirectApproachRunsIntoTheBarAndIsFailedWithTheLinkAndTheBar) {
  const trial::TrialResult direct = run(loadWorld("tank_obstacle", {{"controller.approach", "direct"}}), kValve, 1).result;
  ASSERT_EQ(direct.tasks.size(), 1u);
  EXPECT_FALSE(direct.tasks[0].success);
  const std::string& why = direct.tasks[0].reason;
  EXPECT_EQ(why.rfind("the arm touched the obstacle protective_bar (part", 0), 0u) << why;
  EXPECT_NE(why.find("–protective_bar) at t = "), std::string::npos) << why;
  ASSERT_FALSE(direct.contacts.empty());
  const std::string& pair = direct.contacts.front().pair;
  EXPECT_EQ(pair.substr(pair.size() - std::string("–protective_bar").size()), "–protective_bar") << pair;
  EXPECT_NE(why.find(pair), std::string::npos) << why;

  const trial::TrialResult planned = run(loadWorld("tank_obstacle"), kValve, 1).result;
  EXPECT_TRUE(planned.success()) << describe(planned);
  for (const auto& c : planned.contacts) EXPECT_EQ(c.pair.find("protective_bar"), std::string::npos) << c.pair << " at " << c.time;
}

// The straight joint move from the valve's end to the hot-stab's initial posture meets the bar of
// tank_obstacle in the scene the robot believes in, so the robot plans it (plan_initial_posture)
// and follows the path: nothing touches the bar, and the whole intervention succeeds (seed 1; in
// results/approach/obstacle that move, unplanned, swept a jaw through the bar in most trials).
TEST(Intervention, TheMoveBetweenTasksIsPlannedRoundTheBar) {
  const trial::TrialResult r = run(loadWorld("tank_obstacle"), kBoth, 1).result;
  EXPECT_TRUE(r.success()) << describe(r);
  std::vector<std::string> hotstab = kHotstabPhasesAfterValve;
  hotstab.insert(hotstab.begin(), "plan_initial_posture");
  EXPECT_EQ(phaseNames(r, "hotstab"), hotstab);
  for (const auto& c : r.contacts) EXPECT_EQ(c.pair.find("protective_bar"), std::string::npos) << c.pair << " at " << c.time;
  const mission::PhaseRecord* move = findPhase(r, "hotstab", "move_to_initial_posture");
  ASSERT_NE(move, nullptr);
  EXPECT_TRUE(move->ok) << move->reason;
}

// A valve task that fails with the jaws on the handle leaves the arm touching the valve in the
// scene the robot believes in: the move to the hot-stab is still made, straight, since the gripper
// may leave the object it handled. (results/currents' trial 14: the wrist reaches its left limit
// before the current threshold in a 0.4 m/s harbour current; on the first version of the check,
// which let the gripper touch nothing, its hot-stab and nine others failed at
// plan_initial_posture: "invalid start: the start is in contact: part4_jaw2–valve".)
TEST(Intervention, AfterAValveThatFailedOnItsHandleTheArmStillMovesToTheHotStab) {
  const auto world = loadWorld("harbour", {{"current.gauss_markov.speed.max", "1.5"},
                                           {"current.gauss_markov.speed.mean", "0.4"},
                                           {"current.gauss_markov.speed.sigma", "0.25"}});
  const trial::TrialResult r = run(world, kBoth, 18157333669010708798ull).result;
  ASSERT_EQ(r.tasks.size(), 2u);
  EXPECT_FALSE(r.tasks[0].success);
  EXPECT_EQ(r.tasks[0].failedPhase, "turn_left");
  EXPECT_TRUE(r.tasks[1].success) << describe(r);
  EXPECT_EQ(phaseNames(r, "hotstab"), kHotstabPhasesAfterValve);
}

// ---------------------------------------------------------------------------------------------
// The panel 12 cm farther from the vehicle: its markers still in view and pre-manipulation within
// reach, the manipulation waypoint not.
TEST(Intervention, AValveOutOfReachFailsCleanlyWithItsPhaseAndReason) {
  const model::WorldSpec tank = model::readWorldFile(worldFile("tank"), PANELSIM_SOURCE_DIR).nominal;
  const core::Vec3 p = tank.panel.wMp.translation() + core::Vec3(0.12, 0.0, 0.0);
  std::ostringstream xyz;
  xyz << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  const auto world = loadWorld("tank", {{"panel.pose.xyz", xyz.str()}});

  // The premise, from the robot's own model: pre-manipulation reachable, manipulation not.
  const model::RobotModel& robot = *world->robot;
  const core::Pose bMo = robot.bMo(model::Task::Valve);
  const auto ik = [&](const std::string& waypoint) {
    const core::Vec3 target = robot.waypointInBase(model::Task::Valve, robot.task(model::Task::Valve).waypointOffset(waypoint));
    return model::solvePoseIk(robot.arm, core::poseFromRt(bMo.linear(), target), robot.initialArmPosture(model::Task::Valve),
                              robot.analyticIk ? &*robot.analyticIk : nullptr);
  };
  ASSERT_TRUE(ik("pre_manipulation").solved());
  ASSERT_FALSE(ik("manipulation").solved());

  trial::Intervention out;
  ASSERT_NO_THROW(out = run(world, kValve, 1));
  const trial::TrialResult& r = out.result;
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_FALSE(r.success());
  EXPECT_FALSE(r.tasks[0].success);
  EXPECT_EQ(r.tasks[0].failedPhase, "reach_manipulation") << describe(r);
  EXPECT_FALSE(r.tasks[0].reason.empty());
  // The procedure stopped at the failed phase, which holds the same reason.
  ASSERT_FALSE(r.phases.empty());
  EXPECT_EQ(r.phases.back().name, "reach_manipulation");
  EXPECT_FALSE(r.phases.back().ok);
  EXPECT_EQ(r.phases.back().reason, r.tasks[0].reason);
  for (std::size_t i = 0; i + 1 < r.phases.size(); ++i) EXPECT_TRUE(r.phases[i].ok) << r.phases[i].name;
  expectPhasesInOrder(r);
  // It gave up at once, knowing from its model that the arm cannot get there.
  EXPECT_LT(r.phases.back().end - r.phases.back().start, 0.05);
  EXPECT_NE(r.tasks[0].reason.find("out of reach"), std::string::npos) << r.tasks[0].reason;
  EXPECT_EQ(waypointError(r, "valve", "manipulation"), nullptr);
}

// ---------------------------------------------------------------------------------------------
// The robot's tuning is in the world file (controller.*): two of its timings, set longer, show in
// the phases they time.

TEST(Intervention, TheRobotsTimingsAreWorldKeys) {
  const trial::TrialResult r =
      run(loadWorld("tank", {{"controller.locate_time", "2.5"}, {"controller.gripper_settle_time", "1.5"}}), kValve, 1).result;
  EXPECT_TRUE(r.success()) << describe(r);
  const trial::TrialResult d = run(loadWorld("tank"), kValve, 1).result;
  const auto duration = [](const trial::TrialResult& t, const char* phase) {
    const mission::PhaseRecord* p = findPhase(t, "valve", phase);
    return p ? p->end - p->start : -1.0;
  };
  EXPECT_GE(duration(r, "locate_object"), 2.5);
  EXPECT_LT(duration(d, "locate_object"), 2.0);
  EXPECT_GE(duration(r, "open_gripper"), 1.5);
  EXPECT_LT(duration(d, "open_gripper"), 1.5);  // the jaw's travel (~0.6 s) and the default 0.3 s settle
}

// ---------------------------------------------------------------------------------------------
// Deviations: the robot believes the world file's nominal scene, the truth differs from it. Each
// test runs the valve (seed 1) with one deviation and compares the manipulation waypoint's errors
// with the same trial without it, against the deviation's closed form: a true error vector e0
// plus a displacement d has a norm within |e0| of |d| (the trajectories then differ a little, so
// 3 mm more are allowed). The closed forms are of the deviation alone: these trials have ideal
// joint sensors (the realistic ones' quantisation and noise move e0 by a few mm from one
// trajectory to another; the shipped worlds' tests above keep them).

constexpr double kSlack = 0.003;  // m

const trial::WaypointError& valveManipulation(std::vector<model::Override> deviation, trial::TrialResult& keep) {
  deviation.emplace_back("sensors", "ideal");
  keep = run(loadWorld("tank", deviation), kValve, 1).result;
  const trial::WaypointError* e = waypointError(keep, "valve", "manipulation");
  if (!e) throw std::runtime_error("the manipulation waypoint was not reached: " + describe(keep));
  return *e;
}

const trial::WaypointError& withoutDeviations() {
  static trial::TrialResult r;
  static const trial::WaypointError& e = valveManipulation({}, r);
  return e;
}

TEST(Intervention, AMarkerGluedOffItsDrawingPutsTheHandOffTheValveByTheOffset) {
  // 20 mm along the valve marker's own x (across its plate): the robot locates the valve 20 mm
  // off, reaches where it believes it is, and knows where its hand is.
  trial::TrialResult r;
  const trial::WaypointError& e = valveManipulation({{"deviations.markers.valve_marker.pose", "{xyz: [0.02, 0, 0]}"}}, r);
  const trial::WaypointError& e0 = withoutDeviations();
  EXPECT_LT(e.believedError, 0.01);
  EXPECT_NEAR(e.targetError, 0.02, e0.targetError + kSlack) << "without the deviation " << e0.targetError;
  EXPECT_GT(e.targetError, e0.targetError + 0.01);
}

TEST(Intervention, AMarkerGluedUpItsPlateIntoTheBoardIsNotSeen) {
  // The panel markers lean on their plates at 45°, their y running up the plate toward the board:
  // 20 mm that way (the example) puts the marker's upper edge inside the board (closed
  // form below), so the object marker is not seen and the valve is not located.
  const auto world = loadWorld("tank", {{"deviations.markers.valve_marker.pose", "{xyz: [0, 0.02, 0]}"}});
  for (const auto& k : world->spec.markers) {
    if (k.name != "valve_marker") continue;
    const double h = 0.5 * k.size;
    EXPECT_LT((k.pose * core::Vec3(-h, h, 0.0)).z(), -0.002);  // pMk: z out of the board's face
    EXPECT_LT((k.pose * core::Vec3(h, h, 0.0)).z(), -0.002);
  }
  const trial::TrialResult r = run(world, kValve, 1).result;
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_EQ(r.tasks[0].failedPhase, "locate_object") << describe(r);
  EXPECT_NE(r.tasks[0].reason.find("the object marker was not seen"), std::string::npos) << r.tasks[0].reason;
}

TEST(Intervention, AValveMountedOffItsDrawingIsMissedByTheOffset) {
  // The valve 10 mm along its T-bar from where the drawing (and so its marker's kMo) puts it.
  trial::TrialResult r;
  const trial::WaypointError& e = valveManipulation({{"deviations.panel.valve.pose", "{xyz: [0, 0.01, 0]}"}}, r);
  const trial::WaypointError& e0 = withoutDeviations();
  EXPECT_LT(e.believedError, 0.01);
  EXPECT_NEAR(e.targetError, 0.01, e0.targetError + kSlack) << "without the deviation " << e0.targetError;
  EXPECT_TRUE(r.success()) << describe(r);  // the jaws still straddle the 9 cm bar
}

TEST(Intervention, ACameraMountedOffItsDrawingIsCalibratedAway) {
  // The robot never uses the drawn mount: it calibrates bMc on the gripper marker with the arm
  // calibrated, so the true mount is what it works with, and nothing changes but the noise.
  trial::TrialResult r;
  const trial::WaypointError& e = valveManipulation({{"deviations.cameras.arm_camera.pose", "{xyz: [0.02, 0, 0]}"}}, r);
  const trial::WaypointError& e0 = withoutDeviations();
  EXPECT_LT(e.believedError, 0.01);
  EXPECT_NEAR(e.targetError, e0.targetError, kSlack);
  EXPECT_TRUE(r.success()) << describe(r);
}

TEST(Intervention, AnUpperArmLongerThanDrawnShiftsTheBeliefOfHandAndValveAlike) {
  // Elbow's origin 20 mm out along its x. The calibration bMc = DK(q0)·cMe⁻¹ with the drawn arm
  // carries the kinematic error E0 = DK_drawn(q0)·DK_built(q0)⁻¹ (a translation by the offset turned
  // into the base, |δ| = 20 mm) into bMc, so both the hand (bMc·cMe) and the valve (bMc·cMo) are
  // believed E0 off: the believed error is |δ|, the hand still meets the valve.
  trial::TrialResult r;
  const trial::WaypointError& e = valveManipulation({{"deviations.arm.joints.Elbow.origin", "{xyz: [0.02, 0, 0]}"}}, r);
  const trial::WaypointError& e0 = withoutDeviations();
  EXPECT_NEAR(e.believedError, 0.02, e0.believedError + kSlack) << "without the deviation " << e0.believedError;
  EXPECT_NEAR(e.targetError, e0.targetError, kSlack);
  EXPECT_TRUE(r.success()) << describe(r);
}

// ---------------------------------------------------------------------------------------------
// Determinism: a trial is a function of (world, seed). The harbour draws from every stream (the
// current, the corner noise, the docked base).

TEST(Intervention, TheSameSeedGivesTheSameTrial) {
  const auto world = loadWorld("harbour");
  const trial::Intervention a = run(world, kValve, 1, true);
  const trial::Intervention b = run(world, kValve, 1, true);
  ASSERT_TRUE(a.result.success()) << describe(a.result);

  EXPECT_EQ(a.result.simulatedTime, b.result.simulatedTime);
  ASSERT_EQ(a.result.phases.size(), b.result.phases.size());
  for (std::size_t i = 0; i < a.result.phases.size(); ++i) {
    const auto &p = a.result.phases[i], &q = b.result.phases[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.start, q.start) << p.name;
    EXPECT_EQ(p.end, q.end) << p.name;
    EXPECT_EQ(p.ok, q.ok) << p.name;
    EXPECT_EQ(p.reason, q.reason) << p.name;
  }
  ASSERT_EQ(a.result.waypointErrors.size(), b.result.waypointErrors.size());
  for (std::size_t i = 0; i < a.result.waypointErrors.size(); ++i) {
    EXPECT_EQ(a.result.waypointErrors[i].believedError, b.result.waypointErrors[i].believedError) << i;
    EXPECT_EQ(a.result.waypointErrors[i].targetError, b.result.waypointErrors[i].targetError) << i;
  }
  ASSERT_EQ(a.timeseries.size(), b.timeseries.size());
  ASSERT_FALSE(a.timeseries.empty());
  for (std::size_t i = 0; i < a.timeseries.size(); ++i) {
    const auto &x = a.timeseries[i], &y = b.timeseries[i];
    ASSERT_EQ(x.time, y.time) << "row " << i;
    ASSERT_EQ(x.trueJoints, y.trueJoints) << "row " << i;
    ASSERT_EQ(x.robot.estimatedJoints, y.robot.estimatedJoints) << "row " << i;
    ASSERT_EQ(x.robot.commands.jointVelocity, y.robot.commands.jointVelocity) << "row " << i;
    ASSERT_EQ(x.baseDisplacement, y.baseDisplacement) << "row " << i;
    ASSERT_EQ(x.valveAngle, y.valveAngle) << "row " << i;
    ASSERT_EQ(x.wristCurrent, y.wristCurrent) << "row " << i;
  }

  // And the seed matters: another one draws other noise.
  const trial::Intervention c = run(world, kValve, 3);
  ASSERT_FALSE(c.result.waypointErrors.empty());
  EXPECT_NE(a.result.waypointErrors.front().believedError, c.result.waypointErrors.front().believedError);
}

}  // namespace

// Another arm (issue 15): the 6-DOF test arm, its wrist roll given the ARM5E's motor
// (worlds/arm6_tasks.yaml), turns the valve open and closed through every phase of the flow.
TEST(Intervention, ASixJointArmOpensAndClosesTheValve) {
  const auto world = loadWorld("arm6_tasks");
  ASSERT_EQ(world->arm.dof(), 6);
  const trial::Intervention r = run(world, kValve, 1);
  EXPECT_TRUE(r.result.success()) << describe(r.result);
  EXPECT_EQ(phaseNames(r.result, "valve"), kValvePhases);
}

// And both tasks: the visual controller's correction keeps the joints the marker does not fix
// where the arm has them (VisualKinematicController.OnARedundantArm...), so the believed move
// between the tasks is the true one and the palm stays off link4.
TEST(Intervention, ASixJointArmDoesBothTasks) {
  const trial::TrialResult r = run(loadWorld("arm6_tasks"), kBoth, 1).result;
  EXPECT_TRUE(r.success()) << describe(r);
  EXPECT_EQ(phaseNames(r, "hotstab"), kHotstabPhasesAfterValve);
  for (const auto& c : r.contacts) ADD_FAILURE() << c.pair << " at " << c.time;
}
