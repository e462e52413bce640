// The paper's claim on sensing's detections (corners mode, the studies' default): over random
// motion the controller's tip estimate is never worse than the encoders', and a detection after a
// long loss of the marker cancels what built up meanwhile.
#include <gtest/gtest.h>

#include <cstdio>

#include "control/test_support.hpp"
#include "control/visual_kinematic_controller.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/joint_sensors.hpp"
#include "sensing/kinematic_state.hpp"

using namespace panelsim;

TEST(RandomMotion, ControllerNeverWorseThanEncodersAndRecoversAfterALoss) {
  const double dt = 0.02;  // 50 Hz control, 10 Hz camera
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    core::RandomStream rng(seed, "motion");
    model::WorldSpec spec = model::defaultWorldSpec(PANELSIM_SOURCE_DIR);
    spec.vision.mode = model::VisionMode::Corners;
    // 3–5° offsets appear after the calibration and grow by a drift of 0.1–0.3°/s; the encoders
    // are noisy. Shoulder and elbow err the same way (the case), so their tip errors add
    // instead of cancelling: the claim is about an arm whose readings really are off, and the
    // drift makes the 10 s loss build up an error that dwarfs one detection's.
    const double armSign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) {
      const double sign = i == 1 || i == 2 ? armSign : rng.uniform() < 0.5 ? -1.0 : 1.0;
      spec.arm.encoders.offset[i] = sign * rng.uniform(3, 5) * M_PI / 180;
      spec.arm.encoders.drift[i] = sign * rng.uniform(0.1, 0.3) * M_PI / 180;
    }
    spec.arm.encoders.noise = 0.0005;
    spec.arm.encoders.offsetTime = 0.5;
    const auto world = model::compileWorld(spec);
    sensing::JointSensors joints(world, seed);
    sensing::CameraSensor camera(world, "arm_camera", seed);
    control::VisualKinematicController vkc(world->robot);

    model::JointVector q = world->initialArmPosture(model::Task::Valve), velocity = model::JointVector::Zero(4);
    double worstExcess = -1.0, lossError = 0.0, recovered = -1.0;
    int corrections = 0;
    for (int k = 0; k <= 3000; ++k) {
      const double t = k * dt;
      if (k > 25) {  // hold still for the calibration, then wander
        for (int i = 0; i < 4; ++i) {
          velocity[i] = 0.98 * velocity[i] + rng.normal(0.0, 0.02);
          q[i] = std::clamp(q[i] + velocity[i] * dt, world->arm.armJoint(i).lower, world->arm.armJoint(i).upper);
        }
      }
      model::TrueState s = sensing::kinematicState(*world, q, 0.0, world->spec.vehicle.wMa, t);
      model::Measurements m;
      joints.measure(s, m);
      m.camera = "arm_camera";
      const bool lost = t >= 20.0 && t < 30.0;  // the marker is hidden for 10 s
      m.newFrame = k % 5 == 0 && !lost;
      if (m.newFrame) m.detections = camera.observe(s);
      if (!vkc.initialised()) {
        vkc.initialise(m);
        continue;
      }
      const int before = vkc.corrections();
      vkc.update(m);
      corrections += vkc.corrections() - before;
      const double withController = test::tipError(*world, vkc.joints(), q), without = test::tipError(*world, m.encoders, q);
      // Before the offsets appear the raw encoders are exact: the claim is about a miscalibrated arm.
      if (t >= spec.arm.encoders.offsetTime) worstExcess = std::max(worstExcess, withController - without);
      if (lost) lossError = withController;
      if (t >= 30.0 && recovered < 0.0 && vkc.corrections() > before) recovered = withController;
    }
    std::printf("seed %d: %d corrections, worst (with − without) %+.1f mm; after the 10 s loss %.1f mm, at the next detection %.1f mm\n",
                int(seed), corrections, 1e3 * worstExcess, 1e3 * lossError, 1e3 * recovered);
    ASSERT_TRUE(vkc.initialised());
    EXPECT_GT(corrections, 20);
    EXPECT_LE(worstExcess, 0.0) << "seed " << seed;
    if (recovered >= 0.0) {  // the marker was in view again after the loss
      EXPECT_LT(recovered, 0.02) << "seed " << seed;
      EXPECT_LT(recovered, lossError) << "seed " << seed;
    }
  }
}
