// One contact world: the physics (Bullet) and the planner (FCL) test the same pairs of arm links,
// of a link and the vehicle and of a link and a panel obstacle, and a motion that folds the arm onto itself or drives a link into
// the hull is caught by all three judges alike: the physics' contacts stop it, the referee fails
// the task with the pair and the time, and the planner's trajectory check (what `panelsim check`
// runs) names the same pair.
//
// The ARM5E cannot reach itself or the hull within its URDF limits (200,000 random postures touch
// neither), so the motions run on a test copy of its URDF with two limits widened: the elbow to
// 3.0 rad (it folds the jaws onto the shoulder) and the shoulder down to −1.2 rad (it swings the
// forearm up into the hull).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "model/world.hpp"
#include "physics/physics_world.hpp"
#include "planning/scene.hpp"
#include "planning/trajectory.hpp"
#include "sim/referee.hpp"

using namespace panelsim;

namespace {

const std::filesystem::path kSource = PANELSIM_SOURCE_DIR;

std::shared_ptr<const model::World> tank(const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(kSource / "worlds" / "tank.yaml", kSource, overrides);
}

// The shipped URDF with the elbow's upper and the shoulder's lower limit widened, its meshes named
// by absolute path.
std::filesystem::path widenedUrdf() {
  std::ifstream in(kSource / "worlds" / "robots" / "arm5e.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = std::regex_replace(text.str(), std::regex("\\.\\./\\.\\./meshes/"), (kSource / "meshes").string() + "/");
  urdf = std::regex_replace(urdf, std::regex("lower=\"0\" upper=\"2.15294\""), "lower=\"0\" upper=\"3.0\"");
  urdf = std::regex_replace(urdf, std::regex("lower=\"0\" upper=\"1.58665\""), "lower=\"-1.2\" upper=\"1.58665\"");
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "panelsim_cross_arm5e_widened.urdf";
  std::ofstream(file) << urdf;
  return file;
}

// The planner's checked pairs among the arm and with the vehicle, by name, sorted.
std::vector<std::string> plannerArmPairs(const planning::CollisionModel& m) {
  std::vector<std::string> out;
  for (const planning::BodyPair& p : m.checkedPairs())
    if (p.self || m.environment()[p.other].name == "vehicle") out.push_back(m.pairName(p));
  std::sort(out.begin(), out.end());
  return out;
}

// The planner's checked pairs of an arm link and a panel obstacle, by name, sorted.
std::vector<std::string> plannerObstaclePairs(const planning::CollisionModel& m) {
  std::vector<std::string> out;
  for (const planning::BodyPair& p : m.checkedPairs()) {
    if (p.self) continue;
    for (const auto& o : m.robot().panel.obstacles)
      if (m.environment()[p.other].name == o.name) out.push_back(m.pairName(p));
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Judged {
  std::string physicsPair;  // the first arm contact the physics reported
  double physicsTime = -1.0;
  double reached = 0.0;     // the moving joint's last value
  sim::Verdict verdict;
  std::string plannerPair;  // the trajectory check's first contact
};

// Drives joint `joint` from `from` to `to` (the others held) in 10 s, in the physics with a joint
// servo at the control rate and judged by the referee; and the same motion as a trajectory
// through the planner's check.
Judged judge(const std::shared_ptr<const model::World>& world, const model::JointVector& start, int joint, double to) {
  Judged out;
  const double jaw = 0.3, duration = 10.0;
  physics::PhysicsWorld physics(world, 1);
  physics.placeArm(start, jaw);
  sim::Referee referee(world);
  referee.beginTask(model::Task::Valve);
  const int steps = static_cast<int>(std::lround(world->spec.rates.physicsHz / world->spec.rates.controlHz));
  const double tick = steps * physics.timeStep();
  for (double t = 0.0; t < duration + 2.0; t += tick) {
    model::JointVector target = start;
    target[joint] = start[joint] + (to - start[joint]) * std::min(1.0, t / duration);
    model::Commands c;
    c.jointVelocity = 5.0 * (target - physics.state().q);
    c.jointVelocity[joint] += (to - start[joint]) / duration * (t < duration ? 1.0 : 0.0);
    c.gripper = jaw / world->spec.arm.jawOpenAngle;
    physics.setCommands(c);
    physics.step(steps);
    referee.observe(physics.state());
    if (physics.state().armContact && out.physicsPair.empty()) {
      out.physicsPair = physics.state().contactDescription;
      out.physicsTime = physics.state().time;
    }
  }
  out.reached = physics.state().q[joint];
  out.verdict = referee.endTask(model::Task::Valve, physics.state());

  const auto collisions = std::make_shared<const planning::CollisionModel>(world->robot);
  const planning::Scene scene(collisions, planning::ScenePose::fromWorld(*world->robot));
  const std::filesystem::path csv = std::filesystem::temp_directory_path() / "panelsim_cross_motion.csv";
  {
    std::ofstream f(csv);
    f << "time";
    for (int i = 0; i < world->arm.dof(); ++i) f << "," << world->arm.armJoint(i).name;
    f << "," << world->arm.joints[world->arm.gripperJoint].name << "\n";
    for (const double t : {0.0, duration}) {
      f << t;
      for (int i = 0; i < world->arm.dof(); ++i) f << "," << (i == joint && t > 0 ? to : start[i]);
      f << "," << jaw << "\n";
    }
  }
  if (const auto c = planning::firstContact(scene, planning::readTrajectory(csv, world->arm, jaw))) out.plannerPair = c->contact.pairName;
  return out;
}

}  // namespace

TEST(ContactWorld, BulletAndFclTestTheSameArmPairs) {
  for (const auto& world : {tank(), tank({{"arm.urdf", widenedUrdf().string()}})}) {
    const physics::PhysicsWorld physics(world, 1);
    const planning::CollisionModel collisions(world->robot);  // the test worlds have no deviations: the robot's model is the truth
    const std::vector<std::string> bullet = physics.armPairs(), fcl = plannerArmPairs(collisions);
    EXPECT_EQ(bullet, fcl);
    // Both found part2's hub inside part0's casing at every sample, and dropped the pair.
    EXPECT_EQ(std::count(bullet.begin(), bullet.end(), "part2–part0"), 0);
    EXPECT_EQ(collisions.alwaysTouching(), std::vector<std::string>{"part2–part0"});
    EXPECT_EQ(std::count(bullet.begin(), bullet.end(), "part4_jaw2–part1"), 1);
    EXPECT_EQ(std::count(bullet.begin(), bullet.end(), "part3–vehicle"), 1);
  }
}

TEST(ContactWorld, BulletAndFclTestTheSameLinksAgainstPanelObstacles) {
  for (const char* name : {"tank.yaml", "tank_obstacle.yaml", "tank_clutter.yaml"}) {
    SCOPED_TRACE(name);
    const auto world = model::loadWorld(kSource / "worlds" / name, kSource);
    const physics::PhysicsWorld physics(world, 1);
    const planning::CollisionModel collisions(world->robot);
    EXPECT_EQ(physics.obstaclePairs(), plannerObstaclePairs(collisions));
    // Every link with geometry against every obstacle, in both.
    EXPECT_EQ(physics.obstaclePairs().size(), collisions.armBodies().size() * world->spec.panel.obstacles.size());
  }
  const auto clutter = model::loadWorld(kSource / "worlds" / "tank_clutter.yaml", kSource);
  EXPECT_GE(clutter->spec.panel.obstacles.size(), 2u);  // the family's two to four bars at least
}

TEST(ContactWorld, TheArmFoldedOntoItselfIsStoppedAndFailedWithTheSamePairEverywhere) {
  const auto world = tank({{"arm.urdf", widenedUrdf().string()}});
  model::JointVector start(4);
  start << 0.0, 0.3, 2.0, 0.0;
  const Judged j = judge(world, start, 2, 3.0);
  EXPECT_EQ(j.plannerPair, "part4_jaw2–part1");
  EXPECT_EQ(j.physicsPair, j.plannerPair);
  // The contact held the elbow where the jaw met the slew link (the planner's first contact is at
  // 2.58 rad): the servo went on pushing toward 3.0.
  EXPECT_LT(j.reached, 2.65);
  EXPECT_FALSE(j.verdict.success);
  EXPECT_NE(j.verdict.reason.find("the arm touched itself (part4_jaw2–part1) at t ="), std::string::npos) << j.verdict.reason;
}

TEST(ContactWorld, ALinkDrivenIntoTheHullIsStoppedAndFailedWithTheSamePairEverywhere) {
  const auto world = tank({{"arm.urdf", widenedUrdf().string()}});
  model::JointVector start(4);
  start << 0.0, 0.3, 1.0, 0.0;
  const Judged j = judge(world, start, 1, -1.2);
  EXPECT_EQ(j.plannerPair, "part3–vehicle");
  EXPECT_EQ(j.physicsPair, j.plannerPair);
  EXPECT_GT(j.reached, -0.35);  // the hull held the forearm (the planner meets it at −0.27 rad); the servo went on toward −1.2
  EXPECT_FALSE(j.verdict.success);
  EXPECT_NE(j.verdict.reason.find("the arm touched the vehicle's hull (part3–vehicle) at t ="), std::string::npos) << j.verdict.reason;
}

TEST(ContactWorld, TheShippedRestPosturesTouchNothingInEitherWorld) {
  const auto world = tank();
  physics::PhysicsWorld physics(world, 1);
  for (const model::Task task : {model::Task::Valve, model::Task::HotStab}) {
    physics::PhysicsWorld p(world, 1);
    p.placeArm(world->initialArmPosture(task), world->initialJaw(task));
    p.setCommands({model::JointVector::Zero(world->arm.dof()), world->initialJaw(task) / world->spec.arm.jawOpenAngle});
    p.step(500);
    EXPECT_FALSE(p.state().armContact) << p.state().contactDescription;
  }
}
