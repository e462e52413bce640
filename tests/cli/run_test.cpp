// `panelsim run` on the built binary: its outputs (trial.json, timeseries.csv), its exit status
// for a failed task and for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

const std::vector<std::string> kValvePhases{"initialise",         "locate_object", "plan_approach", "approach_path",
                                            "reach_pre_manipulation", "open_gripper", "stop_object_service", "reach_manipulation",
                                            "turn_right",         "turn_left",     "back_to_pre_manipulation"};

// timeseries.csv's columns (src/sim/timeseries.hpp), the joints named as in worlds/robots/arm5e.urdf.
std::string expectedHeader() {
  std::string h = "time,task,phase";
  for (const char* prefix : {"true_", "est_", "cmd_"})
    for (const char* joint : {"Slew", "Shoulder", "Elbow", "JawRotate"}) h += std::string(",") + prefix + joint;
  h += ",true_jaw,gripper_cmd,wrist_current_A,ee_error_m,base_dx_m,base_dy_m,base_dz_m,valve_angle_rad,connector_depth_m,insertion_force_n,detections,grasp,est_jaw";
  for (const char* body : {"vehicle_", "connector_"})
    for (const char* f : {"x", "y", "z", "qx", "qy", "qz", "qw"}) h += std::string(",") + body + f;
  h += ",water_vx_mps,water_vy_mps,water_vz_mps";
  for (const char* f : {"x", "y", "z", "qx", "qy", "qz", "qw"}) h += std::string(",believed_object_") + f;
  return h + ",target_x_m,target_y_m,target_z_m";
}

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// A fresh output folder (an earlier run's files would hide a missing one).
std::filesystem::path freshDir(const std::string& name) {
  const auto dir = scratchDir(name);
  std::filesystem::remove_all(dir);
  return dir;
}

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// The default panel (worlds/README.md: xyz 1.07, 0.05, −0.9) 12 cm farther from the vehicle: its
// markers in view, pre-manipulation in reach, manipulation not (tests/trial/intervention_test.cpp).
const char* kOutOfReach = "name: out_of_reach\npanel:\n  pose: {xyz: [1.19, 0.05, -0.9]}\n";

}  // namespace

TEST(Run, TheValveTaskWritesItsSummaryAndTimeseries) {
  const auto dir = freshDir("run_valve");
  const RunResult r = runPanelsim("run --task valve --seed 1 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("valve    SUCCEEDED"), std::string::npos) << r.output;

  // trial.json: the summary.
  ASSERT_TRUE(std::filesystem::exists(dir / "trial.json"));
  const nlohmann::json j = readJson(dir / "trial.json");
  EXPECT_TRUE(j.at("success").get<bool>());
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 1u);
  EXPECT_TRUE(j.at("visual_kinematic_controller").get<bool>());
  EXPECT_EQ(std::filesystem::path(j.at("world").get<std::string>()).filename(), "tank.yaml");
  EXPECT_EQ(j.at("flow"), "project");
  // Without tracking (the default) the robot acts on one belief of the valve: the located average.
  EXPECT_EQ(j.at("object_beliefs").size(), 1u);
  ASSERT_EQ(j.at("devices").size(), 1u);
  EXPECT_EQ(j.at("devices")[0].at("nominal_pMo"), j.at("devices")[0].at("true_pMo"));  // no deviations
  const double simulated = j.at("simulated_time_s").get<double>();
  EXPECT_GT(simulated, 5.0);
  ASSERT_EQ(j.at("tasks").size(), 1u);
  const nlohmann::json& task = j.at("tasks")[0];
  EXPECT_EQ(task.at("task"), "valve");
  EXPECT_TRUE(task.at("success").get<bool>());
  EXPECT_EQ(task.at("failed_phase"), "");
  EXPECT_EQ(task.at("reason"), "");
  EXPECT_NEAR(task.at("duration_s").get<double>(), simulated, 1e-9);
  std::vector<std::string> phases;
  double previousEnd = 0.0;
  for (const auto& p : j.at("phases")) {
    phases.push_back(p.at("phase").get<std::string>());
    EXPECT_EQ(p.at("task"), "valve");
    EXPECT_TRUE(p.at("ok").get<bool>()) << p.dump();
    EXPECT_EQ(p.at("reason"), "");
    EXPECT_NEAR(p.at("start_s").get<double>(), previousEnd, 1e-9) << p.dump();
    EXPECT_LE(p.at("start_s").get<double>(), p.at("end_s").get<double>()) << p.dump();
    previousEnd = p.at("end_s").get<double>();
  }
  EXPECT_EQ(phases, kValvePhases);
  EXPECT_NEAR(previousEnd, simulated, 1e-9);
  std::vector<std::string> waypoints;
  for (const auto& e : j.at("waypoint_errors")) {
    waypoints.push_back(e.at("waypoint").get<std::string>());
    EXPECT_GE(e.at("believed_error_m").get<double>(), 0.0);
    EXPECT_GE(e.at("target_error_m").get<double>(), 0.0);
  }
  EXPECT_EQ(waypoints, (std::vector<std::string>{"pre_manipulation", "manipulation", "pre_manipulation"}));

  // timeseries.csv: the documented columns, a row per tick, every phase of the procedure.
  std::ifstream csv(dir / "timeseries.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, expectedHeader());
  const std::size_t columns = csvFields(expectedHeader()).size();
  std::vector<std::string> seenPhases;
  double time = -1.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    const auto f = csvFields(line);
    ASSERT_EQ(f.size(), columns) << "row " << rows << ": " << line;
    const double t = std::stod(f[0]);
    EXPECT_GE(t, time) << "row " << rows;  // in order; a phase that took no time shares its instant
    time = t;
    EXPECT_EQ(f[1], "valve") << "row " << rows;
    if (seenPhases.empty() || seenPhases.back() != f[2]) seenPhases.push_back(f[2]);
    ++rows;
  }
  EXPECT_EQ(seenPhases, kValvePhases);
  EXPECT_GT(rows, static_cast<int>(0.9 * simulated * 50.0));  // 50 Hz control ticks
  EXPECT_NEAR(time, simulated, 0.021);

  // The plot, when matplotlib is there to draw it; otherwise the run says so.
  EXPECT_TRUE(std::filesystem::exists(dir / "joints_valve.png") || r.output.find("warning: no plots") != std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "joints_hotstab.png"));
}

TEST(Run, AFailingTaskExitsOneWithItsPhaseAndReason) {
  const auto dir = freshDir("run_out_of_reach");
  std::filesystem::create_directories(dir);
  const auto world = writeFile(dir / "out_of_reach.yaml", kOutOfReach);
  const RunResult r = runPanelsim("run " + world.string() + " --task valve --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("valve    FAILED in "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" at reach_manipulation: "), std::string::npos) << r.output;
  // The failure is a result, written like any other.
  ASSERT_TRUE(std::filesystem::exists(dir / "out" / "trial.json")) << r.output;
  const nlohmann::json j = readJson(dir / "out" / "trial.json");
  EXPECT_FALSE(j.at("success").get<bool>());
  ASSERT_EQ(j.at("tasks").size(), 1u);
  EXPECT_FALSE(j.at("tasks")[0].at("success").get<bool>());
  EXPECT_EQ(j.at("tasks")[0].at("failed_phase"), "reach_manipulation");
  EXPECT_NE(j.at("tasks")[0].at("reason"), "");
  ASSERT_FALSE(j.at("phases").empty());
  EXPECT_EQ(j.at("phases").back().at("phase"), "reach_manipulation");
  EXPECT_FALSE(j.at("phases").back().at("ok").get<bool>());
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "timeseries.csv"));
}

TEST(Run, BadInputIsExitTwoWithOneLocatedLine) {
  const auto dir = freshDir("run_bad_input");
  std::filesystem::create_directories(dir);
  const std::string out = " --out " + (dir / "out").string();
  const auto badKey = writeFile(dir / "bad_gain.yaml", "name: bad\ncontroller:\n  cartesian_gain: -1\n");
  struct Case {
    std::string arguments;
    std::vector<std::string> says;  // what the one line must name
  };
  const std::vector<Case> cases{
      {"run --task turn", {"--task", "turn"}},
      {"run " + (dir / "missing.yaml").string() + " --task valve", {(dir / "missing.yaml").string() + ": ", "no such file"}},
      {"run " + badKey.string() + " --task valve", {badKey.string() + ":3: ", "controller.cartesian_gain"}},
      {"run --task valve --seed abc", {"--seed", "abc"}},
      {"run --task valve --seed -1", {"--seed", "-1"}},
      {"run --task valve --seed 18446744073709551616", {"--seed", "18446744073709551616"}},
      // Another arm's world without the task's posture: the key it must give.
      {"run " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/arm6.yaml --task hotstab", {"arm6.yaml: tasks.hotstab.initial_posture: missing: "}},
  };
  for (const Case& c : cases) {
    const RunResult r = runPanelsim(c.arguments + out);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1) << c.arguments << "\n" << r.output;
    for (const std::string& s : c.says) EXPECT_NE(r.output.find(s), std::string::npos) << c.arguments << " should name " << s << ":\n" << r.output;
    // Nothing ran, so nothing was written.
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trial.json")) << c.arguments;
  }
}

// The seed paper's flow as published (--flow paper): the direct approach, the valve turned to a
// position stop, the socket located once, the object's estimates tracked while its service runs.
// Its outcome on tank.yaml, seed 1: the hot-stab is unplugged and plugged back; the valve is left
// short of open, because the jaws turn about 0.35 rad freely before they meet the T-bar and the
// position stop turns the wrist by the drawn range alone (about 1.2 of the valve's 1.57 rad).
TEST(Run, ThePapersFlowRunsBothTasksAndLeavesTheValveShortOfOpen) {
  const auto dir = freshDir("run_paper_flow");
  const RunResult r = runPanelsim("run --flow paper --seed 1 --out " + dir.string());
  ASSERT_EQ(r.status, 1) << r.output;
  const nlohmann::json j = readJson(dir / "trial.json");
  EXPECT_EQ(j.at("flow"), "paper");
  EXPECT_EQ(j.at("sensors"), "realistic");
  ASSERT_EQ(j.at("tasks").size(), 2u);
  const nlohmann::json &valve = j.at("tasks")[0], &hotstab = j.at("tasks")[1];
  EXPECT_EQ(valve.at("failed_phase"), "referee") << valve.dump();
  EXPECT_NE(valve.at("reason").get<std::string>().find("the valve never opened"), std::string::npos) << valve.dump();
  EXPECT_TRUE(hotstab.at("success").get<bool>()) << hotstab.dump();
  std::vector<std::string> valvePhases, hotstabPhases;
  for (const auto& p : j.at("phases")) (p.at("task") == "valve" ? valvePhases : hotstabPhases).push_back(p.at("phase").get<std::string>());
  EXPECT_EQ(valvePhases, (std::vector<std::string>{"initialise", "locate_object", "reach_pre_manipulation", "open_gripper", "stop_object_service",
                                                    "reach_manipulation", "turn_right", "turn_left", "back_to_pre_manipulation"}));
  EXPECT_EQ(std::count(hotstabPhases.begin(), hotstabPhases.end(), "relocate_socket"), 0);
  EXPECT_EQ(std::count(hotstabPhases.begin(), hotstabPhases.end(), "plan_approach"), 0);
  // Tracking: after the located average, every later estimate up to stop_object_service is a belief.
  int valveBeliefs = 0, hotstabBeliefs = 0;
  for (const auto& b : j.at("object_beliefs")) ++(b.at("task") == "valve" ? valveBeliefs : hotstabBeliefs);
  EXPECT_GT(valveBeliefs, 10);
  EXPECT_GT(hotstabBeliefs, 10);
  // The socket's push, tick by tick: its greatest value over the hot-stab's rows is the task's peak.
  std::istringstream csv(readFile(dir / "timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = csvFields(line);
  const auto column = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  ASSERT_LT(column("insertion_force_n"), static_cast<long>(header.size()));
  double peak = 0.0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = csvFields(line);
    if (f[column("task")] == "hotstab") peak = std::max(peak, std::stod(f[column("insertion_force_n")]));
  }
  EXPECT_GT(peak, 1.0);
  EXPECT_NEAR(peak, hotstab.at("insertion_force_n").get<double>(), 0.01);
}
