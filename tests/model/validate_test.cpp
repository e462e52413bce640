// validate on specs built in code: the bounds and the rules between keys that a world file gets,
// named by key path. (world_keys_test runs every bound through a file and a spec side by side.)
#include "model/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "model/test_support.hpp"
#include "model/world.hpp"

using namespace panelsim;

namespace {

model::WorldSpec defaults() { return model::defaultWorldSpec(test::sourceDir()); }

std::string refusal(const model::WorldSpec& spec) {
  try {
    model::validate(spec);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Validate, ANegativeVehicleMassIsRefusedWithItsKeyPath) {
  model::WorldSpec spec = defaults();
  spec.vehicle.mass = -1.0;
  EXPECT_EQ(refusal(spec), "vehicle.mass: must be > 0, got -1");
  // compileWorld refuses it too, before any URDF or mesh is opened.
  try {
    model::compileWorld(spec);
    ADD_FAILURE() << "compiled";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.keyPath(), "vehicle.mass");
    EXPECT_EQ(e.reason(), "must be > 0, got -1");
  }
}

TEST(Validate, ListsAndNamedEntriesAreNamedByElement) {
  model::WorldSpec spec = defaults();
  spec.vehicle.inertia.y() = std::nan("");
  EXPECT_EQ(refusal(spec), "vehicle.inertia[1]: must be a finite number, got nan");
  spec = defaults();
  spec.cameras.front().fx = 0.0;
  EXPECT_EQ(refusal(spec), "cameras.arm_camera.fx: must be > 0, got 0");
  spec = defaults();
  spec.current.harmonics.push_back({});
  spec.current.harmonics.push_back({});
  spec.current.harmonics[1].period = -2.0;
  EXPECT_EQ(refusal(spec), "current.harmonics.1.period: must be > 0, got -2");
  spec = defaults();
  spec.arm.torqueLimit = {60.0, 120.0, -1.0, 15.0};
  EXPECT_EQ(refusal(spec), "arm.torque_limit[2]: must be > 0, got -1");
  spec = defaults();
  spec.tasks.hotstab.waypoints.back().offset = 0.7;
  EXPECT_EQ(refusal(spec), "tasks.hotstab.waypoints.plug: must be in [-0.5, 0.5], got 0.7");
}

TEST(Validate, RulesBetweenKeysHoldForASpec) {
  const auto expect = [](void (*edit)(model::WorldSpec&), const std::string& message) {
    model::WorldSpec spec = defaults();
    edit(spec);
    EXPECT_EQ(refusal(spec), message);
  };
  expect([](model::WorldSpec& w) { w.rates.controlHz = 2000.0; }, "rates.control_hz: must not exceed physics_hz");
  expect([](model::WorldSpec& w) { w.panel.valve.initialAngle = 2.0; }, "panel.valve.initial_angle: must be within range (1.5707963267948966)");
  expect([](model::WorldSpec& w) { w.panel.hotstab.detentTravel = 0.2; }, "panel.hotstab.detent_travel: must be shorter than insertion_length");
  expect([](model::WorldSpec& w) { w.panel.valve.graspZone.max().z() = -0.01; }, "panel.valve.grasp_zone.max: must exceed min on every axis");
  expect([](model::WorldSpec& w) { w.panel.valve.stemInertia = 1e-6; },
         "panel.valve.stem_inertia: the valve's stem_inertia must be at least viscous_friction / rates.physics_hz (0.0003 kg·m²) for the "
         "step to resolve it");
  expect([](model::WorldSpec& w) { w.panel.obstacles = {{"bar", {}, {}, {}}, {"bar", {}, {}, {}}}; },
         "panel.obstacles.1.name: 'bar' is used by an earlier obstacle");
  expect([](model::WorldSpec& w) { w.panel.obstacles = {{"vehicle", {}, {}, {}}}; },
         "panel.obstacles.0.name: 'vehicle' names a built-in body; choose another");
  expect([](model::WorldSpec& w) { w.current.gmHeading.mean = 2e9; }, "current.gauss_markov.heading.mean: must lie within [min, max]");
  // A speed's min below 0 counts as 0 (compiling raises it), for a spec as for a file.
  expect([](model::WorldSpec& w) { w.current.gmSpeed.mean = -0.1; }, "current.gauss_markov.speed.mean: must lie within [min, max]");
  expect([](model::WorldSpec& w) { w.perturbation.sinusoids = {{7, 1.0, 5.0, 0.0}}; },
         "perturbation.sinusoids.0.axis: must be one of x, y, z, roll, pitch, yaw (0 to 5), got 7");
  expect([](model::WorldSpec& w) { w.perturbation.table = {{0.0, {1.0, 2.0}}}; },
         "perturbation.table.0.values: expected 6 numbers (x y z roll pitch yaw), got 2");
  expect([](model::WorldSpec& w) { w.perturbation.sinusoids = {{0, 1.0, 5.0, 0.0}}; },
         "perturbation.sinusoids: a wrench cannot move a fixed vehicle: set vehicle.mode: docked, or perturbation.kind: displacement");
  expect([](model::WorldSpec& w) { w.cameras.front().distortion = {0.1}; },
         "cameras.arm_camera.distortion: expected 4, 5 or 8 coefficients (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]])");
  expect([](model::WorldSpec& w) { w.markers.front().object = "valve"; }, "markers.gripper.object: only a marker attached to the panel locates a device");
  expect([](model::WorldSpec& w) { w.markers.back().dictionary = "DICT_7X7"; },
         "markers.hotstab_marker.dictionary: 'DICT_7X7' is not one of: DICT_4X4_50, DICT_4X4_100, DICT_5X5_50, DICT_6X6_50, DICT_ARUCO_ORIGINAL");
  expect([](model::WorldSpec& w) { w.vision.detector.thresholdWindowMin = 30; },
         "vision.detector.threshold_window_max: must not be below threshold_window_min");
  expect([](model::WorldSpec& w) { w.controller.leftLimit = 3.0; }, "controller.left_limit: must be below right_limit");
}

TEST(Validate, AFileHearsTheSameRulesAtItsLines) {
  // The rules between keys, broken in a file: the same reasons, located where the file wrote them.
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_validate_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "rules.yaml";
  std::ofstream(file) << "name: rules\ncontroller:\n  right_limit: 0.5\n  left_limit: 1.0\n";
  try {
    model::loadWorld(file, test::sourceDir());
    ADD_FAILURE() << "loaded";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":4: controller.left_limit: must be below right_limit");
  }
  // A key the file leaves out is located at its section.
  std::ofstream(file) << "name: rules\ncontroller:\n  right_limit: -2.0\n";
  try {
    model::loadWorld(file, test::sourceDir());
    ADD_FAILURE() << "loaded";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":3: controller.left_limit: must be below right_limit");
  }
}
