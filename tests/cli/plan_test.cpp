#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

TEST(Plan, PlansPrintsAndWritesTheApproach) {
  const auto csv = scratchDir("plan") / "valve_pre.csv";
  const RunResult r = runPanelsim("plan --task valve --waypoint pre_manipulation --out " + csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* text : {"valve: initial → pre_manipulation", "planner RRTConnect (seed 1", "solved in", "verified continuously",
                           "length", "clearance", "wrote"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  }
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time,Slew,Shoulder,Elbow,JawRotate,JawOpening");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.substr(0, 8), "0,0,1,1.");  // the valve's initial posture (0, 1.0, 1.4, 0)
}

TEST(Plan, TheSameSeedPrintsTheSamePath) {
  const std::string args = "plan " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank_obstacle.yaml --task valve --waypoint pre_manipulation --seed 9";
  const RunResult a = runPanelsim(args), b = runPanelsim(args);
  ASSERT_EQ(a.status, 0) << a.output;
  const auto path = [](const std::string& out) { return out.substr(out.find("path:")); };
  EXPECT_EQ(path(a.output).substr(0, path(a.output).find("clearance")), path(b.output).substr(0, path(b.output).find("clearance")));
  EXPECT_NE(a.output.find("tank_obstacle"), std::string::npos);
}

TEST(Plan, BadArgumentsAreBadInput) {
  RunResult r = runPanelsim("plan --task valve --waypoint grasp");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: --waypoint: task valve has no waypoint 'grasp' (it has: pre_manipulation, manipulation)"), std::string::npos)
      << r.output;
  r = runPanelsim("plan --task valve --waypoint manipulation --planner RRTconnect");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("unknown planner 'RRTconnect'"), std::string::npos) << r.output;
  EXPECT_EQ(runPanelsim("plan --task door --waypoint manipulation").status, 2);
}

TEST(Plan, ABudgetOfCollisionChecksEndsThePlanningAndIsAWholeNumber) {
  // Around the bar the detour takes more than 5 checks: the budget ends the search, and says so.
  const std::string args = "plan " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank_obstacle.yaml --task valve --waypoint pre_manipulation";
  RunResult r = runPanelsim(args + " --checks 5");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("at most 5 collision checks or 60 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no path found by RRTConnect within 5 collision checks"), std::string::npos) << r.output;
  // By default the world's controller.planning_checks.
  r = runPanelsim(args);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("at most 500000 collision checks"), std::string::npos) << r.output;
  for (const char* bad : {"0", "-1", "1.5", ""}) {
    r = runPanelsim(args + " --checks '" + bad + "'");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--checks"), std::string::npos) << bad << ": " << r.output;
  }
}

TEST(Plan, AnUnreachableWaypointFailsTheTask) {
  const auto file = writeFile(scratchDir("plan_far") / "far.yaml", "panel:\n  pose: {xyz: [2.5, 0.05, -0.9]}\n");
  const RunResult r = runPanelsim("plan " + file.string() + " --task valve --waypoint pre_manipulation");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("out of reach"), std::string::npos) << r.output;
}

TEST(Plan, ASixJointArmPlansWithItsPosturesAndAsksForThemWithout) {
  const std::string worlds = std::string(PANELSIM_SOURCE_DIR) + "/worlds/";
  const auto csv = scratchDir("plan_arm6") / "approach.csv";
  RunResult r = runPanelsim("plan " + worlds + "arm6_tasks.yaml --task valve --waypoint pre_manipulation --out " + csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("verified continuously"), std::string::npos) << r.output;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time,slew,shoulder,elbow,wrist_pitch,wrist_yaw,wrist_roll,jaw");
  // The planned path passes check on the world without postures.
  r = runPanelsim("check " + worlds + "arm6.yaml --trajectory " + csv.string());
  EXPECT_EQ(r.status, 0) << r.output;
  r = runPanelsim("plan " + worlds + "arm6.yaml --task hotstab --waypoint pre_manipulation");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("arm6.yaml: tasks.hotstab.initial_posture: missing: "), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}
