#include "control/visual_kinematic_controller.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "control/test_support.hpp"
#include "core/error.hpp"

using namespace panelsim;

namespace {

model::JointVector offsets(double shoulder, double elbow) {
  model::JointVector o = model::JointVector::Zero(4);
  o[1] = shoulder, o[2] = elbow;
  return o;
}

}  // namespace

TEST(VisualKinematicController, InitialisationRecoversTheCameraPose) {
  const auto world = test::defaultWorld();
  control::VisualKinematicController vkc(world->robot);
  const model::JointVector q = world->initialArmPosture(model::Task::Valve);
  ASSERT_TRUE(test::markerInView(*world, q, 0.3));
  EXPECT_FALSE(vkc.initialise(test::measure(*world, 0.0, q, 0.3, offsets(0, 0), false)));
  ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q, 0.3, offsets(0, 0), true)));
  const core::Pose bMc = test::trueBMc(*world);
  EXPECT_LT((vkc.bMc().translation() - bMc.translation()).norm(), 1e-9);
  EXPECT_LT(core::rotationAngleBetween(vkc.bMc().linear(), bMc.linear()), 1e-9);
}

TEST(VisualKinematicController, TheJawOpeningEntersTheMarkerChain) {
  // cMe must not depend on α even though cMm does: mMe(α) undoes the jaw's motion.
  const auto world = test::defaultWorld();
  control::VisualKinematicController vkc(world->robot);
  const model::JointVector q = world->initialArmPosture(model::Task::Valve);
  vkc.initialise(test::measure(*world, 0.0, q, 0.0, offsets(0, 0), true));
  const core::Pose cMe = test::trueBMc(*world).inverse() * model::tipPose(world->arm, q);
  for (double jaw : {0.0, 0.4, 1.0}) {
    const core::Pose c = vkc.cMe(test::trueCMm(*world, q, jaw), jaw);
    EXPECT_LT((c.translation() - cMe.translation()).norm(), 1e-9) << jaw;
    EXPECT_GT((test::trueCMm(*world, q, jaw).translation() - test::trueCMm(*world, q, 0.0).translation()).norm(), jaw > 0 ? 1e-3 : -1.0);
  }
}

TEST(VisualKinematicController, CancelsShoulderAndElbowOffsets) {
  const auto world = test::defaultWorld();
  core::RandomStream rng(41, "postures");
  const model::JointVector offset = offsets(5.0 * M_PI / 180, 5.0 * M_PI / 180);
  for (int trial = 0; trial < 50; ++trial) {
    control::VisualKinematicController vkc(world->robot);
    const model::JointVector q0 = world->initialArmPosture(model::Task::Valve);
    ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q0, 0.0, offsets(0, 0), true)));
    const model::JointVector q = test::postureInView(*world, rng, 0.0, 0.5, 1.0);
    vkc.update(test::measure(*world, 1.0, q, 0.0, offset, true));
    ASSERT_EQ(vkc.lastStatus(), control::CorrectionStatus::Applied);
    EXPECT_LT(test::tipError(*world, vkc.joints(), q), 0.01);
    EXPECT_GT(test::tipError(*world, q + offset, q), 0.05);
  }
}

TEST(VisualKinematicController, DeadReckonsWhileUnseenAndCancelsTheErrorAtTheNextDetection) {
  const auto world = test::defaultWorld();
  control::VisualKinematicController vkc(world->robot);
  model::JointVector q = world->initialArmPosture(model::Task::Valve);
  ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q, 0.0, offsets(0, 0), true)));
  // 10 s without the marker, the encoders drifting 0.5°/s on the shoulder while the arm moves.
  const double dt = 0.02;
  model::JointVector drift = model::JointVector::Zero(4);
  drift[1] = 0.5 * M_PI / 180;
  for (int k = 1; k <= 500; ++k) {
    q[0] += 0.01 * dt;
    vkc.update(test::measure(*world, k * dt, q, 0.0, drift * (k * dt), false));
  }
  const double lost = test::tipError(*world, vkc.joints(), q);
  EXPECT_GT(lost, 0.03);                         // 5° of drift have built up
  EXPECT_LT(std::abs(vkc.joints()[0] - q[0]), 1e-9);  // the slew's motion was tracked
  vkc.update(test::measure(*world, 10.02, q, 0.0, drift * 10.02, true));
  EXPECT_LT(test::tipError(*world, vkc.joints(), q), 1e-6);
}

TEST(VisualKinematicController, NeverWorseThanTheEncodersOverRandomMotion) {
  const auto world = test::defaultWorld();
  const double dt = 0.02;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    core::RandomStream rng(seed, "motion");
    control::VisualKinematicController vkc(world->robot);
    model::JointVector q = world->initialArmPosture(model::Task::Valve);
    ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q, 0.0, offsets(0, 0), true)));
    // Offsets of 1–5° appear after the calibration and grow by a drift; the arm wanders smoothly
    // within its limits. (A drift that shrinks the offset can make the raw reading momentarily
    // better than a correction made long ago: the paper's claim is about errors that build up.)
    model::JointVector offset(4), drift(4), velocity = model::JointVector::Zero(4);
    for (int i = 0; i < 4; ++i) {
      const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
      offset[i] = sign * rng.uniform(1, 5) * M_PI / 180, drift[i] = sign * rng.uniform(0, 0.05) * M_PI / 180;
    }
    for (int k = 1; k <= 3000; ++k) {
      const double t = k * dt;
      for (int i = 0; i < 4; ++i) {
        velocity[i] = 0.98 * velocity[i] + rng.normal(0.0, 0.02);
        q[i] = std::clamp(q[i] + velocity[i] * dt, world->arm.armJoint(i).lower, world->arm.armJoint(i).upper);
      }
      const model::JointVector error = offset + drift * t;
      const bool frame = k % 5 == 0;  // 10 Hz camera
      model::Measurements m = test::measure(*world, t, q, 0.0, error, frame && test::markerInView(*world, q, 0.0));
      m.newFrame = frame;
      vkc.update(m);
      ASSERT_LE(test::tipError(*world, vkc.joints(), q), test::tipError(*world, q + error, q) + 1e-9) << "seed " << seed << " t " << t;
    }
    EXPECT_GT(vkc.corrections(), 10) << "seed " << seed;
  }
}

TEST(VisualKinematicController, OptionsBeyondThePaper) {
  const auto world = test::defaultWorld();
  const model::JointVector q = world->initialArmPosture(model::Task::Valve);
  const model::JointVector offset = offsets(5.0 * M_PI / 180, 0.0);
  // Jump rejection: a correction larger than maxJump is ignored.
  control::VisualKinematicController strict(world->robot, "gripper", {0.01, 1.0});
  strict.initialise(test::measure(*world, 0.0, q, 0.0, offsets(0, 0), true));
  strict.update(test::measure(*world, 0.1, q, 0.0, offset, true));
  EXPECT_EQ(strict.lastStatus(), control::CorrectionStatus::Jump);
  EXPECT_GT(test::tipError(*world, strict.joints(), q), 0.03);
  // Blending: half the correction per detection.
  control::VisualKinematicController blended(world->robot, "gripper", {0.0, 0.5});
  blended.initialise(test::measure(*world, 0.0, q, 0.0, offsets(0, 0), true));
  blended.update(test::measure(*world, 0.1, q, 0.0, offset, true));
  EXPECT_NEAR(blended.joints()[1], q[1] + 0.5 * offset[1], 1e-6);
}

TEST(VisualKinematicController, NeedsAMarkerOnTheArm) {
  EXPECT_THROW(control::VisualKinematicController(test::defaultWorld()->robot, "valve_marker"), core::InputError);
}

TEST(VisualKinematicController, OnARedundantArmASightingMovesTheJointsNoFurtherThanItMust) {
  // worlds/arm6_tasks.yaml's 6-joint arm: the marker fixes the tool's position and roll, not the
  // posture of the joints beside them. Correcting a 3° shoulder offset must bring the believed
  // joints near the true ones, not pull the redundant ones toward a preferred posture: that had
  // put the believed slew 1 rad off the true one in a trial, and the true arm folded onto itself.
  const auto world = model::loadWorld(std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / "arm6_tasks.yaml", PANELSIM_SOURCE_DIR);
  ASSERT_EQ(world->arm.dof(), 6);
  ASSERT_FALSE(world->robot->analyticIk.has_value());
  core::RandomStream rng(7, "arm6 postures");
  model::JointVector offset = model::JointVector::Zero(6);
  offset[1] = 3.0 * M_PI / 180;
  for (int trial = 0; trial < 20; ++trial) {
    control::VisualKinematicController vkc(world->robot);
    const model::JointVector q0 = world->initialArmPosture(model::Task::Valve);
    ASSERT_TRUE(vkc.initialise(test::measure(*world, 0.0, q0, 0.0, model::JointVector::Zero(6), true)));
    // A posture near the initial one (the random postures of the 4-joint tests seldom show a
    // 6-joint arm's marker to the camera).
    model::JointVector q = q0;
    do {
      for (int i = 0; i < 6; ++i) q[i] = q0[i] + rng.uniform(-0.3, 0.3);
    } while (!test::markerInView(*world, q, 0.0));
    vkc.update(test::measure(*world, 1.0, q, 0.0, offset, true));
    ASSERT_EQ(vkc.lastStatus(), control::CorrectionStatus::Applied);
    EXPECT_LT(test::tipError(*world, vkc.joints(), q), 1e-3);
    EXPECT_LT((vkc.joints() - q).cwiseAbs().maxCoeff(), 2.0 * offset[1]) << "trial " << trial;
  }
}
