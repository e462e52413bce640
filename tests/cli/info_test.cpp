#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "cli/run.hpp"

using namespace panelsim::test;

TEST(Info, DefaultWorldPrintsTheModelAndReachableWaypoints) {
  const RunResult r = runPanelsim("info");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* text : {"world: tank", "Slew", "Shoulder", "Elbow", "JawRotate", "JawOpening", "arm_camera", "gripper",
                           "pre_manipulation", "manipulation", "unplug", "plug", "reach envelope"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text;
  }
  EXPECT_EQ(r.output.find("UNREACHABLE"), std::string::npos) << r.output;
}

TEST(Info, HelpAnswers) {
  const RunResult r = runPanelsim("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("info"), std::string::npos);
  EXPECT_EQ(runPanelsim("info --help").status, 0);
  EXPECT_EQ(runPanelsim("no-such-command").status, 2);
}

TEST(Info, AnUnreachableValveIsReported) {
  const auto dir = scratchDir("info_unreachable");
  const auto file = writeFile(dir / "far.yaml", "panel:\n  pose: {xyz: [2.5, 0.05, -0.9]}\n");
  const RunResult r = runPanelsim("info " + file.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("UNREACHABLE"), std::string::npos) << r.output;
}

struct BadWorld {
  const char* name;
  std::string yaml;
  std::string expected;  // a part of the one-line error, after "panelsim: <file>"
};

class MalformedWorld : public ::testing::TestWithParam<BadWorld> {};

TEST_P(MalformedWorld, GivesALocatedErrorAndStatus2) {
  const BadWorld& bad = GetParam();
  const auto dir = scratchDir("info_malformed");
  const auto file = writeFile(dir / (std::string(bad.name) + ".yaml"), bad.yaml);
  const RunResult r = runPanelsim("info " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string want = "panelsim: " + file.string() + bad.expected;
  EXPECT_NE(r.output.find(want), std::string::npos) << "want: " << want << "\ngot:  " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

const std::string kRoot = PANELSIM_SOURCE_DIR;
const std::string kArm6 = "arm:\n  urdf: " + kRoot + "/worlds/robots/arm6.urdf\n  base_link: arm_base\n  tip_link: tool\n";

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedWorld,
    ::testing::Values(
        BadWorld{"broken_yaml", "panel:\n  valve: [1, 2\n", ":3: broken YAML"},
        BadWorld{"duplicate_top", "name: a\nvehicle: {mode: docked}\nname: b\n", ":3: name: duplicate key (first at line 1)"},
        BadWorld{"duplicate_nested", "panel:\n  valve:\n    mass: 1\n    mass: 2\n", ":4: panel.valve.mass: duplicate key (first at line 3)"},
        BadWorld{"duplicate_in_list", "perturbation:\n  table:\n    - {t: 0, t: 1, values: [0,0,0,0,0,0]}\n",
                 ":3: perturbation.table.0.t: duplicate key (first at line 3)"},
        BadWorld{"not_a_map", "- 1\n- 2\n", ":1: the top level must be a mapping"},
        BadWorld{"unknown_top", "name: x\npanle: {}\n", ":2: panle: unknown key (did you mean 'panel'?)"},
        BadWorld{"unknown_nested", "panel:\n  valve:\n    frictoin: 1\n", ":3: panel.valve.frictoin: unknown key"},
        BadWorld{"wrong_type", "panel:\n  valve:\n    mass: heavy\n", ":3: panel.valve.mass: expected a number, got 'heavy'"},
        BadWorld{"negative_mass", "vehicle:\n  mass: -98\n", ":2: vehicle.mass: must be > 0, got -98"},
        BadWorld{"nan", "panel:\n  valve:\n    breakaway_torque: .nan\n", ":3: panel.valve.breakaway_torque: must be a finite number"},
        BadWorld{"inf", "vehicle:\n  dock:\n    linear_stiffness: inf\n", ":3: vehicle.dock.linear_stiffness: must be a finite number"},
        BadWorld{"negative_size", "markers:\n  gripper:\n    size: -0.05\n", ":3: markers.gripper.size: must be > 0"},
        BadWorld{"bad_choice", "vehicle:\n  mode: floating\n", ":2: vehicle.mode: 'floating' is not one of: fixed, docked"},
        BadWorld{"short_vector", "panel:\n  pose: {xyz: [1, 2]}\n", ":2: panel.pose.xyz: expected a list of 3 numbers"},
        BadWorld{"missing_mesh", "panel:\n  mesh: nowhere.obj\n", ":2: panel.mesh: no such file"},
        BadWorld{"unsupported_mesh", "panel:\n  mesh: " + kRoot + "/worlds/tank.yaml\n", ":2: panel.mesh:"},
        BadWorld{"missing_urdf", "arm:\n  urdf: robots/none.urdf\n", ":2: arm.urdf: no such file"},
        BadWorld{"urdf_not_a_chain", "arm:\n  urdf: " + kRoot + "/worlds/robots/arm5e.urdf\n  tip_link: part0\n",
                 ":2: arm.urdf:"},
        BadWorld{"encoder_count", "arm:\n  encoders:\n    offset: [0.1, 0.2]\n", ":3: arm.encoders.offset: expected 4 numbers"},
        BadWorld{"posture_limits", "tasks:\n  valve:\n    initial_posture: [0, 3.0, 1.4, 0, 0]\n",
                 ":3: tasks.valve.initial_posture[1]: joint Shoulder at 3 is outside its limits"},
        BadWorld{"unknown_waypoint", "tasks:\n  valve:\n    waypoints: {pre_manipulaton: -0.07}\n",
                 ":3: tasks.valve.waypoints.pre_manipulaton: unknown key (did you mean 'pre_manipulation'?)"},
        BadWorld{"turbidity", "vision:\n  water:\n    turbidity: -1\n", ":3: vision.water.turbidity: must be in [0, 20], got -1"},
        BadWorld{"refinement", "vision:\n  detector:\n    corner_refinement: sharp\n", ":3: vision.detector.corner_refinement: 'sharp' is not one of"},
        BadWorld{"threshold_windows", "vision:\n  detector:\n    threshold_window_min: 31\n    threshold_window_max: 21\n",
                 ":4: vision.detector.threshold_window_max: must not be below threshold_window_min"},
        BadWorld{"marker_link", "markers:\n  gripper:\n    attached_to: part9\n", ":3: markers.gripper.attached_to: 'part9' is neither"},
        BadWorld{"gm_without_model", "current:\n  gauss_markov:\n    speed: {mean: 0.2}\n", ":2: current.gauss_markov: is given but model"},
        BadWorld{"table_order", "perturbation:\n  table:\n    - {t: 1, values: [0,0,0,0,0,0]}\n    - {t: 0.5, values: [0,0,0,0,0,0]}\n",
                 ":4: perturbation.table.1.t: times must increase"},
        BadWorld{"sinusoid_axis", "perturbation:\n  sinusoids:\n    - {axis: w, amplitude: 1}\n",
                 ":3: perturbation.sinusoids.0.axis: 'w' is not one of"},
        BadWorld{"wrench_on_fixed", "perturbation:\n  sinusoids:\n    - {axis: x, amplitude: 10}\n",
                 ":2: perturbation.sinusoids: a wrench cannot move a fixed vehicle"},
        BadWorld{"stem_inertia", "panel:\n  valve:\n    stem_inertia: 1e-5\n",
                 ":3: panel.valve.stem_inertia: the valve's stem_inertia must be at least"},
        BadWorld{"grasp_zone", "panel:\n  hotstab:\n    grasp_zone: {min: [0, 0, 0], max: [0.01, 0.01, 0]}\n",
                 ":3: panel.hotstab.grasp_zone.max: must exceed min on every axis"},
        BadWorld{"physics_key", "physics:\n  solver_iteration: 5\n", ":2: physics.solver_iteration: unknown key (did you mean 'solver_iterations'?)"},
        BadWorld{"jaw_open", "arm:\n  jaw_open: 2.0\n", ":2: arm.jaw_open: must not exceed the gripper joint's upper limit"},
        BadWorld{"obstacle_builtin_name", "panel:\n  obstacles:\n    - {name: vehicle, mesh: " + kRoot + "/meshes/protective_bar.obj}\n",
                 ":3: panel.obstacles.0.name: 'vehicle' names a built-in body"},
        BadWorld{"obstacle_without_mesh", "panel:\n  obstacles:\n    - {name: bar}\n", ":3: panel.obstacles.0.mesh: missing"},
        BadWorld{"obstacle_missing_mesh", "panel:\n  obstacles:\n    - {name: bar, mesh: nowhere.obj}\n",
                 ":3: panel.obstacles.0.mesh: no such file"},
        BadWorld{"deviation_unknown_key", "deviations:\n  markers:\n    valve_marker:\n      colour: 1\n",
                 ":4: deviations.markers.valve_marker.colour: unknown key"},
        BadWorld{"deviation_pose_of_4", "deviations:\n  panel:\n    pose: {xyz: [0, 0, 0, 1]}\n",
                 ":3: deviations.panel.pose.xyz: expected a list of 3 numbers, got 4"},
        BadWorld{"deviation_no_marker", "deviations:\n  markers:\n    valve_maker:\n      size: 0.001\n",
                 ":3: deviations.markers.valve_maker: the world has no marker of that name (it has: gripper, valve_marker, hotstab_marker)"},
        BadWorld{"deviation_no_joint", "deviations:\n  arm:\n    joints:\n      Knee: {zero: 0.1}\n", ":4: deviations.arm.joints.Knee: not a joint of"},
        BadWorld{"deviation_no_camera", "deviations:\n  cameras:\n    stereo_left: {fx: 1}\n", ":3: deviations.cameras.stereo_left: the world has no camera"},
        BadWorld{"deviation_nan", "deviations:\n  cameras:\n    arm_camera: {fx: .nan}\n", ":3: deviations.cameras.arm_camera.fx: must be a finite number"},
        BadWorld{"deviation_size", "deviations:\n  markers:\n    gripper: {size: -0.08}\n", ":3: deviations.markers.gripper.size: leaves the marker a side of 0 m"},
        BadWorld{"deviation_distortion_count", "deviations:\n  cameras:\n    arm_camera: {distortion: [0.1]}\n",
                 ":3: deviations.cameras.arm_camera.distortion: expected 5 coefficients"},
        BadWorld{"ideal_sensors_with_noise", "sensors: ideal\narm:\n  encoders:\n    noise: 0.001\n",
                 ":4: arm.encoders.noise: is given but sensors is ideal (noiseless): leave one of them out"},
        BadWorld{"bad_sensors", "sensors: perfect\n", ":1: sensors: 'perfect' is not one of: realistic, ideal"},
        BadWorld{"deviation_zero_of_fixed", "deviations:\n  arm:\n    joints:\n      part4_base_to_end_effector: {zero: 0.1}\n",
                 ":4: deviations.arm.joints.part4_base_to_end_effector.zero: a fixed joint has no zero"},
        BadWorld{"deviation_range", "deviations:\n  panel:\n    valve: {range: -2}\n", ":3: deviations.panel.valve.range: leaves the valve a range of"},
        // Another arm: per-joint lists are counted against its URDF, at the key the file wrote.
        BadWorld{"arm6_encoder_count", kArm6 + "  encoders:\n    offset: [0, 0, 0, 0]\n",
                 ":6: arm.encoders.offset: expected 6 numbers (one per arm joint: 6 moving joints from 'arm_base' to 'tool' in "},
        BadWorld{"arm6_torque_count", kArm6 + "  torque_constant: [10, 10, 10, 2]\n",
                 ":5: arm.torque_constant: expected 6 numbers (one per arm joint: 6 moving joints from 'arm_base' to 'tool' in "},
        BadWorld{"arm6_preferred_count", kArm6 + "controller:\n  preferred_posture: [0, 0.78, 0.78, 1.57]\n",
                 ":6: controller.preferred_posture: expected 6 values (one per arm joint: 6 moving joints"}),
    [](const ::testing::TestParamInfo<BadWorld>& info) { return std::string(info.param.name); });

TEST(Info, ABadSetIsLocatedAtItsOverride) {
  // An overridden key has no line in the file: the error names the override.
  for (const auto& [set, want] : std::vector<std::pair<std::string, std::string>>{
           {"deviations.markers.nosuch.pose.xyz.1=0.01",
            "panelsim: override deviations.markers.nosuch.pose.xyz.1=0.01: deviations.markers.nosuch: the world has no marker of that name"},
           {"deviations.markers.valve_marker.pose={xyz: [0, 0.02, 0, 1]}",
            "panelsim: override deviations.markers.valve_marker.pose={xyz: [0, 0.02, 0, 1]}: deviations.markers.valve_marker.pose.xyz: expected a "
            "list of 3 numbers, got 4"},
           {"deviations.arm.joints.Knee.zero=0.1", "panelsim: override deviations.arm.joints.Knee.zero=0.1: deviations.arm.joints.Knee: not a joint"},
           {"panel.pose.rpy.2=nan", "panelsim: override panel.pose.rpy.2=nan: panel.pose.rpy: must be a finite number"}}) {
    const RunResult r = runPanelsim("info --set '" + set + "'");
    EXPECT_EQ(r.status, 2) << set << ": " << r.output;
    EXPECT_NE(r.output.find(want), std::string::npos) << "want: " << want << "\ngot:  " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
}

TEST(Info, ShowsTheDeviationsOfTheTruthApartFromTheNominalScene) {
  const RunResult r = runPanelsim("info --set 'deviations.markers.valve_marker.pose.xyz.1=0.02' --set panel.pose.rpy.2=-1.4");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("panel: at world (+1.070, +0.050, -0.900), rpy (+1.571, +0.000, -1.400) rad"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("marker valve_marker pose xyz (+0.000, +0.020, +0.000) m"), std::string::npos) << r.output;
}

TEST(Info, AMissingWorldFileIsBadInput) {
  const RunResult r = runPanelsim("info /nonexistent/world.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("panelsim: /nonexistent/world.yaml: no such file"), std::string::npos) << r.output;
}

TEST(Info, ASixJointArmWithoutTaskPosturesIsDescribed) {
  const RunResult r = runPanelsim("info " + kRoot + "/worlds/arm6.yaml");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* text : {"chain arm_base → tool: 6 joints, gripper jaw; analytic IK: no (numeric only)", "wrist_yaw", "wrist_roll",
                           "initial posture not given (tasks.valve.initial_posture); IK from the preferred posture",
                           "gripper         on jaw_upper", "reach envelope (tip over a 5^6 grid"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  }
}
