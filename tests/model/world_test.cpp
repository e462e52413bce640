#include "model/world.hpp"

#include <gtest/gtest.h>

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
  for (const char* name : {"tank.yaml", "tank_perturbed.yaml", "tank_misaligned.yaml", "harbour.yaml"}) {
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
  for (const char* name : {"tank.yaml", "tank_perturbed.yaml", "tank_misaligned.yaml", "harbour.yaml"}) {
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
