#include "model/world.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/test_support.hpp"

using namespace panelsim;

namespace {
std::shared_ptr<const model::World> load(const std::string& name, const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(test::sourceDir() / "worlds" / name, test::sourceDir(), overrides);
}
}  // namespace

TEST(World, EveryShippedWorldLoads) {
  for (const char* name : {"tank.yaml", "tank_perturbed.yaml", "tank_misaligned.yaml", "harbour.yaml", "tank_obstacle.yaml", "tank_clutter.yaml"}) {
    SCOPED_TRACE(name);
    const auto w = load(name);
    EXPECT_EQ(w->arm.dof(), 4);
    EXPECT_TRUE(w->robot->analyticIk.has_value());
    EXPECT_FALSE(w->panelMesh.triangles.empty());
  }
  EXPECT_EQ(load("harbour.yaml")->spec.current.model, model::CurrentModel::GaussMarkov);
  EXPECT_EQ(load("tank_perturbed.yaml")->spec.perturbation.sinusoids.size(), 3u);
}

TEST(World, EveryWaypointIsReachableInEveryShippedWorld) {
  for (const char* name : {"tank.yaml", "tank_perturbed.yaml", "tank_misaligned.yaml", "harbour.yaml", "tank_obstacle.yaml", "tank_clutter.yaml"}) {
    const auto w = load(name)->robot;  // the waypoints as the robot believes them
    for (const model::Task task : {model::Task::Valve, model::Task::HotStab}) {
      for (const auto& wp : w->task(task).waypoints) {
        SCOPED_TRACE(std::string(name) + " " + model::taskName(task) + " " + wp.name);
        const core::Vec3 p = w->waypointInBase(task, wp.offset);
        EXPECT_FALSE(w->analyticIk->solve(p, 0.0).empty());
      }
    }
  }
}

TEST(World, InTheAlignedTankTheToolPointsAlongEachApproach) {
  // The devices face the slew axis, so at every waypoint the tool axis is within a few degrees of
  // the object's z axis (the 4-DOF arm cannot choose its orientation: along the 20 cm from the
  // hot-stab's unplug to its plug waypoint its tool axis turns by 2.5°, and unplug is 3.1° off).
  const auto w = load("tank.yaml")->robot;
  for (const model::Task task : {model::Task::Valve, model::Task::HotStab}) {
    const core::Pose bMo = w->bMo(task);
    for (const auto& wp : w->task(task).waypoints) {
      SCOPED_TRACE(std::string(model::taskName(task)) + " " + wp.name);
      const core::Vec3 p = w->waypointInBase(task, wp.offset);
      const model::IkResult r = model::solvePoseIk(w->arm, core::poseFromRt(bMo.linear(), p),
                                                   w->initialArmPosture(task), &*w->analyticIk);
      ASSERT_TRUE(r.solved());
      const double angle = std::acos(model::tipPose(w->arm, r.q).linear().col(2).dot(bMo.linear().col(2)));
      EXPECT_LT(angle, 3.5 * M_PI / 180.0);
    }
  }
}

TEST(World, OverridesGoThroughTheSameChecks) {
  const auto w = load("tank.yaml", {{"panel.valve.breakaway_torque", "0.9"}, {"arm.encoders.offset", "5deg"}});
  EXPECT_EQ(w->spec.panel.valve.breakawayTorque, 0.9);
  EXPECT_NEAR(w->spec.arm.encoders.offset[2], 5.0 * M_PI / 180.0, 1e-15);
  EXPECT_THROW(load("tank.yaml", {{"panel.valve.breakaway_torque", "-1"}}), core::InputError);
  EXPECT_THROW(load("tank.yaml", {{"panel.vlave.mass", "1"}}), core::InputError);
}

TEST(World, PanelClutterAddsTheFamilysBlocksAsObstaclesDrawnFromItsSeed) {
  const auto a = load("tank_clutter.yaml"), again = load("tank_clutter.yaml"), b = load("tank_clutter.yaml", {{"panel.clutter.seed", "2"}});
  const auto& obstacles = a->spec.panel.obstacles;
  ASSERT_GE(obstacles.size(), 2u);  // two to four bars, up to two boxes
  ASSERT_EQ(a->obstacleMeshes.size(), obstacles.size());
  EXPECT_EQ(a->robot->panel.obstacles.size(), obstacles.size());
  EXPECT_EQ(obstacles[0].name, "bar_0");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    ASSERT_TRUE(obstacles[i].block);
    EXPECT_EQ(a->obstacleMeshes[i].triangles.size(), 12u);
    EXPECT_NEAR(a->obstacleMeshes[i].volume(), obstacles[i].block->prod(), 1e-12);
    ASSERT_LT(i, again->spec.panel.obstacles.size());
    EXPECT_TRUE(obstacles[i].pMx.isApprox(again->spec.panel.obstacles[i].pMx));
  }
  EXPECT_FALSE(b->spec.panel.obstacles[0].pMx.isApprox(obstacles[0].pMx));
  // A clutter key needs both its family and its seed, located at the world's key.
  try {
    load("tank.yaml", {{"panel.clutter.seed", "1"}});
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("panel.clutter.family"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load("tank_clutter.yaml", {{"panel.clutter.seed", "-1"}}), core::InputError);
  EXPECT_THROW(load("tank_clutter.yaml", {{"panel.clutter.family", "no_such_family.yaml"}}), core::InputError);
}

TEST(World, SensorsAreRealisticByDefaultAndIdealOnRequest) {
  // worlds/README.md: 12-bit encoders with 0.0005 rad of noise, 0.05 A on each joint current;
  // `sensors: ideal` is today's noiseless arm, its miscalibration (offsets) kept.
  const auto realistic = load("tank.yaml");
  EXPECT_EQ(realistic->spec.arm.encoders.noise, 0.0005);
  EXPECT_NEAR(realistic->spec.arm.encoders.resolution, 2.0 * M_PI / 4096.0, 1e-15);
  EXPECT_EQ(realistic->spec.arm.encoders.currentNoise, 0.05);
  EXPECT_EQ(realistic->robot->arm.dof(), realistic->arm.dof());
  const auto ideal = load("tank.yaml", {{"sensors", "ideal"}, {"arm.encoders.offset", "1deg"}});
  EXPECT_EQ(ideal->spec.arm.encoders.noise, 0.0);
  EXPECT_EQ(ideal->spec.arm.encoders.resolution, 0.0);
  EXPECT_EQ(ideal->spec.arm.encoders.currentNoise, 0.0);
  EXPECT_NEAR(ideal->spec.arm.encoders.offset[0], M_PI / 180.0, 1e-15);
}

namespace {
// A world for the 6-DOF test arm written to a scratch folder, naming the arm by its full path.
std::filesystem::path arm6World(const std::string& name, const std::string& extra) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_model_arm6";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << "arm:\n  urdf: " << (test::sourceDir() / "worlds" / "robots" / "arm6.urdf").string()
                      << "\n  base_link: arm_base\n  tip_link: tool\n"
                      << extra;
  return file;
}
std::string loadError(const std::filesystem::path& file, const std::vector<model::Override>& overrides = {}) {
  try {
    model::loadWorld(file, test::sourceDir(), overrides);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(World, TheArm5eKeepsItsOwnPerJointValues) {
  const auto w = load("tank.yaml");
  EXPECT_EQ(w->spec.arm.torqueLimit, (std::vector<double>{60.0, 120.0, 80.0, 15.0}));
  EXPECT_EQ(w->spec.arm.torqueConstant, (std::vector<double>{10.0, 10.0, 10.0, 2.0}));
  EXPECT_EQ(w->spec.arm.encoders.offset, std::vector<double>(4, 0.0));
  EXPECT_EQ(w->robot->controller.preferredPosture, (std::vector<double>{0.0, 0.78, 0.78, 1.57}));
  EXPECT_EQ(w->robot->task(model::Task::Valve).initialPosture, (std::vector<double>{0.0, 1.0, 1.4, 0.0, 0.0}));
  EXPECT_EQ(w->robot->marker("gripper")->attachedTo, "part4_jaw2");
}

TEST(World, ASixJointArmLoadsWithDefaultsSizedToIt) {
  const auto w = load("arm6.yaml");
  // The truth, the robot's model and every per-joint value follow the URDF's 6 joints.
  EXPECT_EQ(w->arm.dof(), 6);
  EXPECT_EQ(w->robot->arm.dof(), 6);
  EXPECT_FALSE(w->robot->analyticIk.has_value());
  EXPECT_EQ(w->arm.joints[w->arm.gripperJoint].name, "jaw");
  EXPECT_EQ(w->spec.arm.torqueLimit.size(), 6u);
  EXPECT_EQ(w->spec.arm.torqueLimit[2], 80.0);
  EXPECT_NEAR(w->spec.arm.torqueConstant[2], 80.0 / 7.5, 1e-12);  // not the ARM5E's 10
  EXPECT_EQ(w->spec.arm.encoders.offset, std::vector<double>(6, 0.0));
  EXPECT_EQ(w->robot->controller.preferredPosture.size(), 6u);
  EXPECT_EQ(w->robot->marker("gripper")->attachedTo, "jaw_upper");
  // No task postures: the world loads, and what needs one names the key.
  EXPECT_FALSE(w->robot->hasInitialPosture(model::Task::Valve));
  try {
    w->robot->initialArmPosture(model::Task::HotStab);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.keyPath(), "tasks.hotstab.initial_posture");
    EXPECT_NE(std::string(e.what()).find("(7 numbers: the 6 moving joints from 'arm_base' to 'tool' in "), std::string::npos) << e.what();
  }
  EXPECT_EQ(w->robot->restJaw(), 0.0);
  const auto tasks = load("arm6_tasks.yaml");
  EXPECT_EQ(tasks->initialArmPosture(model::Task::Valve).size(), 6);
  EXPECT_EQ(tasks->robot->initialJaw(model::Task::Valve), 0.0);
}

TEST(World, OneNumberIsEveryJointOfTheLoadedArm) {
  const auto w = model::loadWorld(arm6World("broadcast", "  encoders: {offset: 0.01, drift: 0}\n"), test::sourceDir());
  EXPECT_EQ(w->spec.arm.encoders.offset, std::vector<double>(6, 0.01));
  EXPECT_EQ(w->spec.arm.encoders.drift, std::vector<double>(6, 0.0));
  // One element of a list the file does not write (a study factor), on the arm's sixth joint.
  const auto one = load("arm6.yaml", {{"arm.encoders.offset.5", "0.02"}});
  EXPECT_EQ(one->spec.arm.encoders.offset, (std::vector<double>{0, 0, 0, 0, 0, 0.02}));
  // A list of six is six values.
  const auto six = model::loadWorld(arm6World("six", "  torque_limit: [1, 2, 3, 4, 5, 6]\n"), test::sourceDir());
  EXPECT_EQ(six->spec.arm.torqueLimit, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(World, AListOfTheWrongLengthNamesItsKeyAndTheJointCount) {
  const auto encoders = arm6World("four_offsets", "  encoders:\n    offset: [0, 0, 0, 0]\n");
  std::string e = loadError(encoders);
  EXPECT_NE(e.find(encoders.string() + ":6: arm.encoders.offset: expected 6 numbers (one per arm joint: 6 moving joints from 'arm_base' to "
                                       "'tool' in "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("arm6.urdf) or one number for all, got 4"), std::string::npos) << e;
  const auto torque = arm6World("four_torques", "  torque_limit: [60, 120, 80, 15]\n");
  e = loadError(torque);
  EXPECT_NE(e.find(torque.string() + ":5: arm.torque_limit: expected 6 numbers (one per arm joint: 6 moving joints"), std::string::npos) << e;
  const auto posture = arm6World("short_posture", "tasks:\n  valve:\n    initial_posture: [0, 1.0, 1.4, 0, 0]\n");
  e = loadError(posture);
  EXPECT_NE(e.find(posture.string() + ":7: tasks.valve.initial_posture: expected 7 values (the arm joints (6 moving joints"), std::string::npos) << e;
  EXPECT_NE(e.find(", then the jaw), got 5"), std::string::npos) << e;
  // The ARM5E's worlds count 4.
  e = loadError(test::sourceDir() / "worlds" / "tank.yaml", {{"arm.torque_constant", "[1, 2, 3, 4, 5, 6]"}});
  EXPECT_NE(e.find("arm.torque_constant: expected 4 numbers (one per arm joint: 4 moving joints from 'kinematic_base' to 'end_effector'"),
            std::string::npos)
      << e;
}

TEST(World, TheSixJointArmsDeviationsReachOnlyTheTruth) {
  const auto w = load("arm6_tasks.yaml", {{"deviations.arm.joints.wrist_yaw.origin.xyz.0", "0.004"}});
  const int j = w->arm.jointIndex("wrist_yaw");
  // As built = as designed · deviation, in the designed joint frame.
  const core::Vec3 d = (w->robot->arm.joints[j].origin.inverse() * w->arm.joints[j].origin).translation();
  EXPECT_LT((d - core::Vec3(0.004, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_EQ(w->spec.arm.torqueLimit.size(), 6u);
}
