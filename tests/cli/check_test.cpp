#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

const std::string kHeader = "time,Slew,Shoulder,Elbow,JawRotate\n";
// A sideways sweep of the closed gripper across the front of the valve's T-bar: both samples are
// clear, the motion between them clips the bar by about 2 mm (found by tests/planning/motion_test.cpp).
const std::string kClip = kHeader + "0,-0.041849,1.362758,1.247734,1.569385\n2,0.516534,1.356568,1.253526,1.572030\n";

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

}  // namespace

TEST(Check, TheDefaultWorldIsClear) {
  const auto dir = scratchDir("check_clear");
  const RunResult r = runPanelsim("check --junit " + (dir / "report.xml").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "PASS "), 4) << r.output;
  for (const char* item : {"rest posture (valve)", "rest posture (hotstab)", "planned approach (valve)", "planned approach (hotstab)"})
    EXPECT_NE(r.output.find(item), std::string::npos) << item;
  const std::string xml = readFile(dir / "report.xml");
  EXPECT_NE(xml.find("<testsuites name=\"panelsim check\" tests=\"4\" failures=\"0\""), std::string::npos) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 4);
  EXPECT_EQ(count(xml, "<failure"), 0);
}

TEST(Check, AClipBetweenTwoSamplesFailsTheCheck) {
  const auto dir = scratchDir("check_clip");
  const auto file = writeFile(dir / "clip.csv", kClip);
  const RunResult r = runPanelsim("check --trajectory " + file.string() + " --junit " + (dir / "report.xml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL trajectory " + file.string() + ": collision at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("–valve, penetration "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(between samples)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check: 5 items, 1 with a collision"), std::string::npos) << r.output;
  const std::string xml = readFile(dir / "report.xml");
  EXPECT_NE(xml.find("tests=\"5\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 5);
  EXPECT_EQ(count(xml, "<failure message=\"collision at t = "), 1) << xml;
  EXPECT_NE(xml.find("<testcase name=\"trajectory " + file.string() + "\""), std::string::npos) << xml;
}

TEST(Check, ASampleInContactGivesItsTimeAndDepth) {
  const auto dir = scratchDir("check_sample");
  // The third sample drives the tool through the valve toward the panel.
  const auto file = writeFile(dir / "into.csv", kHeader + "0,0,1,1.4,0\n1,0.25,1.2014,1.3875,1.5708\n2.5,0.25,1.5,1.1,1.5708\n");
  const RunResult r = runPanelsim("check --trajectory " + file.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("collision at t = "), std::string::npos) << r.output;
}

TEST(Check, PlannedPathsPassTheCheck) {
  const auto dir = scratchDir("check_planned");
  const auto approach = dir / "approach.csv", grasp = dir / "grasp.csv";
  ASSERT_EQ(runPanelsim("plan --task hotstab --waypoint pre_manipulation --out " + approach.string()).status, 0);
  ASSERT_EQ(runPanelsim("plan --task hotstab --waypoint manipulation --out " + grasp.string()).status, 0);
  RunResult r = runPanelsim("check --trajectory " + approach.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("PASS trajectory " + approach.string()), std::string::npos) << r.output;
  // The grasp leg closes on the connector: a contact, unless the check is told it is a grasp.
  r = runPanelsim("check --trajectory " + grasp.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("–hotstab_connector"), std::string::npos) << r.output;
  EXPECT_EQ(runPanelsim("check --grasp hotstab --trajectory " + grasp.string()).status, 0);
}

struct BadTrajectory {
  const char* name;
  std::string csv;
  std::string expected;  // after "panelsim: <file>"
};

class MalformedTrajectory : public ::testing::TestWithParam<BadTrajectory> {};

TEST_P(MalformedTrajectory, IsALocatedErrorWithStatus2) {
  const BadTrajectory& bad = GetParam();
  const auto file = writeFile(scratchDir("check_bad") / (std::string(bad.name) + ".csv"), bad.csv);
  const RunResult r = runPanelsim("check --trajectory " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string want = "panelsim: " + file.string() + bad.expected;
  EXPECT_NE(r.output.find(want), std::string::npos) << "want: " << want << "\ngot:  " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line, before any check: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedTrajectory,
    ::testing::Values(
        BadTrajectory{"missing_column", "time,Slew,Shoulder,JawRotate\n0,0,1,0\n", ":1: Elbow: missing column"},
        BadTrajectory{"missing_time", "Slew,Shoulder,Elbow,JawRotate\n0,1,1.4,0\n", ":1: time: missing column"},
        BadTrajectory{"unknown_joint", "time,Slew,Shoulder,Elbow,Wrist\n0,0,1,1.4,0\n", ":1: Wrist: unknown joint (the columns are time and Slew"},
        BadTrajectory{"mimic_joint", kHeader.substr(0, kHeader.size() - 1) + ",JawOpeningMimic\n0,0,1,1.4,0,0\n",
                      ":1: JawOpeningMimic: follows JawOpening (a mimic joint)"},
        BadTrajectory{"duplicate", "time,Slew,Slew,Shoulder,Elbow,JawRotate\n", ":1: Slew: appears twice"},
        BadTrajectory{"non_monotonic", kHeader + "0,0,1,1.4,0\n1,0,1,1.4,0\n1,0,1,1.4,0\n", ":4: time: must increase from row to row (1 after 1)"},
        BadTrajectory{"nan", kHeader + "0,0,1,1.4,0\n# a comment\n1,0,nan,1.4,0\n", ":4: Shoulder: must be a finite number, got nan"},
        BadTrajectory{"not_a_number", kHeader + "0,0,1,1.4,zero\n", ":2: JawRotate: 'zero' is not a number"},
        BadTrajectory{"past_limits", kHeader + "0,0,1,1.4,0\n1,0,1.7,1.4,0\n", ":3: Shoulder: 1.7 is past the joint's limits [0, 1.58665]"},
        BadTrajectory{"short_row", kHeader + "0,0,1,1.4\n", ":2: expected 5 values, got 4"},
        BadTrajectory{"no_rows", kHeader, ":1: no samples after the header"},
        BadTrajectory{"empty", "", ": empty: expected a header line"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Check, AMissingTrajectoryFileIsBadInput) {
  const RunResult r = runPanelsim("check --trajectory /nonexistent/t.csv");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: /nonexistent/t.csv: no such file"), std::string::npos) << r.output;
}

TEST(Check, ATrajectoryPastTheSizeLimitIsRefusedBeforeItIsRead) {
  const auto file = scratchDir("check_huge") / "huge.csv";
  writeFile(file, "time,Slew,Shoulder,Elbow,JawRotate\n");
  std::filesystem::resize_file(file, 2ull << 30);  // sparse: nothing is written
  const RunResult r = runPanelsim("check --trajectory " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: " + file.string() + ": is 2 GiB, more than the 64 MiB a trajectory file may have"), std::string::npos) << r.output;
  std::filesystem::remove(file);
}

namespace {
const std::string kWorlds = std::string(PANELSIM_SOURCE_DIR) + "/worlds/";
// The 6-DOF test arm folded as for the valve, then its wrist swept through its extra joints.
const std::string kArm6Sweep =
    "time,slew,shoulder,elbow,wrist_pitch,wrist_yaw,wrist_roll\n0,0,1,1.4,0,0,0\n2,0,1,1.4,0.4,-0.3,1.0\n4,-0.2,1.1,1.3,-0.3,0.3,-1.0\n";
}  // namespace

TEST(Check, ASixJointArmsTrajectoryIsCheckedWithoutTaskPostures) {
  const auto dir = scratchDir("check_arm6");
  const auto file = writeFile(dir / "sweep.csv", kArm6Sweep);
  const RunResult r = runPanelsim("check " + kWorlds + "arm6.yaml --trajectory " + file.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("SKIP valve task: the world gives no tasks.valve.initial_posture"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("SKIP hotstab task: the world gives no tasks.hotstab.initial_posture"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS trajectory " + file.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check: 1 items, 0 with a collision"), std::string::npos) << r.output;
}

TEST(Check, TaskItemsNeedTheTaskPosturesAndSayWhichKey) {
  const RunResult r = runPanelsim("check " + kWorlds + "arm6.yaml");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: " + kWorlds + "arm6.yaml: tasks.valve.initial_posture: missing: this command needs the valve task's "
                          "initial posture, which a world for this arm must give (7 numbers: the 6 moving joints from 'arm_base' to 'tool' in "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count(r.output, "\n"), 1) << "one line: " << r.output;
  // With the postures given, every task item runs on the 6-DOF arm.
  const RunResult given = runPanelsim("check " + kWorlds + "arm6_tasks.yaml");
  EXPECT_EQ(given.status, 0) << given.output;
  EXPECT_EQ(count(given.output, "PASS "), 4) << given.output;
}
