// The visual kinematic controller on detections from the sensing layer, in each fidelity mode,
// with true states made from kinematics (no physics).
#include <gtest/gtest.h>

#include <cstdio>

#include "control/test_support.hpp"
#include "control/visual_kinematic_controller.hpp"
#include "sensing/camera_sensor.hpp"
#include "sensing/joint_sensors.hpp"
#include "sensing/kinematic_state.hpp"

using namespace panelsim;

namespace {

// A world in the given vision mode, its encoders offset 5° on shoulder and elbow from t = 1 s.
std::shared_ptr<const model::World> offsetWorld(model::VisionMode mode) {
  model::WorldSpec spec = model::defaultWorldSpec(PANELSIM_SOURCE_DIR);
  spec.vision.mode = mode;
  spec.arm.encoders.offset = {0.0, 5.0 * M_PI / 180, 5.0 * M_PI / 180, 0.0};
  spec.arm.encoders.offsetTime = 1.0;
  return model::compileWorld(spec);
}

struct Sensors {
  sensing::JointSensors joints;
  sensing::CameraSensor camera;
  Sensors(const std::shared_ptr<const model::World>& w, std::uint64_t seed) : joints(w, seed), camera(w, "arm_camera", seed) {}
  model::Measurements measure(const model::TrueState& s, bool frame) {
    model::Measurements m;
    joints.measure(s, m);
    m.newFrame = frame;
    m.camera = "arm_camera";
    if (frame) m.detections = camera.observe(s);
    return m;
  }
};

// Errors of the controller's tip estimate at postures where the marker is 0.5–1 m away.
std::vector<double> correctedErrors(model::VisionMode mode, int postures, std::vector<double>* raw = nullptr) {
  const auto world = offsetWorld(mode);
  core::RandomStream rng(77, "postures");
  std::vector<double> errors;
  for (int trial = 0; trial < postures; ++trial) {
    Sensors sensors(world, 100 + trial);
    control::VisualKinematicController vkc(world->robot);
    const model::JointVector q0 = world->initialArmPosture(model::Task::Valve);
    if (!vkc.initialise(sensors.measure(sensing::kinematicState(*world, q0, 0.0, world->spec.vehicle.wMa, 0.0), true))) {
      ADD_FAILURE() << "the marker is not detected in the initial posture";
      return errors;
    }
    const model::JointVector q = test::postureInView(*world, rng, 0.0, 0.5, 1.0);
    const model::TrueState s = sensing::kinematicState(*world, q, 0.0, world->spec.vehicle.wMa, 2.0);
    const model::Measurements m = sensors.measure(s, true);
    vkc.update(m);
    if (vkc.lastStatus() != control::CorrectionStatus::Applied) continue;  // not detected there
    errors.push_back(test::tipError(*world, vkc.joints(), q));
    if (raw) raw->push_back(test::tipError(*world, m.encoders, q));
  }
  return errors;
}

}  // namespace

TEST(ControllerAccuracy, CancelsFiveDegreeOffsetsInEveryMode) {
  for (model::VisionMode mode : {model::VisionMode::Ideal, model::VisionMode::Corners, model::VisionMode::Image}) {
    std::vector<double> raw;
    const std::vector<double> e = correctedErrors(mode, 60, &raw);
    ASSERT_GE(e.size(), 40u) << "too few detections";
    const double worst = *std::max_element(e.begin(), e.end());
    double mean = 0;
    for (double x : e) mean += x / e.size();
    std::printf("mode %d: %zu detections, tip error mean %.1f mm, worst %.1f mm; uncorrected at least %.1f mm\n", int(mode), e.size(),
                1e3 * mean, 1e3 * worst, 1e3 * *std::min_element(raw.begin(), raw.end()));
    // The bounds: 1 cm ideal, 2 cm image; corners mode, made to err like image mode, gets
    // the image bound with a margin for its own draws.
    EXPECT_LT(worst, mode == model::VisionMode::Ideal ? 0.01 : mode == model::VisionMode::Image ? 0.02 : 0.025);
    EXPECT_GT(*std::min_element(raw.begin(), raw.end()), 0.05);
  }
}

TEST(VisualKinematicController, CalibratesTheCameraWhereItIsMountedNotWhereItWasDrawn) {
  // The camera mounted 2.7 cm and 2° off its drawing: initialising on the gripper marker with a
  // calibrated arm finds bMc = the true mount (nominal · deviation), whatever the robot model says.
  model::WorldSpec spec = model::defaultWorldSpec(PANELSIM_SOURCE_DIR);
  spec.vision.mode = model::VisionMode::Ideal;
  spec.sensors = model::SensorsMode::Ideal;  // exact encoders too: the calibration is then exact
  model::DeviationSpec d;
  d.cameras["arm_camera"].pose = core::makePose({0.02, -0.01, 0.015}, {0.01, -0.02, 0.03});
  const auto world = model::compileWorld(spec, d);
  Sensors sensors(world, 1);
  control::VisualKinematicController vkc(world->robot);
  const model::JointVector q0 = world->initialArmPosture(model::Task::Valve);
  ASSERT_TRUE(vkc.initialise(sensors.measure(sensing::kinematicState(*world, q0, 0.0), true)));
  const core::Pose trueBMc = world->spec.cameras.front().pose;  // mounted on the arm base
  EXPECT_LT((vkc.bMc().translation() - trueBMc.translation()).norm(), 2e-4);
  EXPECT_LT(core::rotationAngleBetween(vkc.bMc().linear(), trueBMc.linear()), 1e-3);
  EXPECT_GT((world->robot->cameras.front().pose.translation() - trueBMc.translation()).norm(), 0.025);
}
