#include <gtest/gtest.h>

#include "cli/run.hpp"

using namespace panelsim::test;

TEST(Render, WritesAPngOfTheDefaultWorld) {
  const auto out = scratchDir("render") / "frame.png";
  std::filesystem::remove(out);
  const RunResult r = runPanelsim("render --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("gripper"), std::string::npos) << r.output;  // detected back in its own frame
  std::ifstream png(out, std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(Render, EveryShippedWorldSeesTheGripperMarkerInBothInitialPostures) {
  // Where the visual kinematic controller calibrates bMc: a task run on its own starts there.
  for (const std::string world : {"tank", "tank_perturbed", "tank_misaligned", "harbour", "tank_obstacle"}) {
    for (const std::string task : {"valve", "hotstab"}) {
      const RunResult r = runPanelsim("render " + std::string(PANELSIM_SOURCE_DIR) + "/worlds/" + world + ".yaml --task " + task +
                                      " --out " + (scratchDir("render") / "initial.png").string());
      ASSERT_EQ(r.status, 0) << r.output;
      EXPECT_NE(r.output.find("gripper"), std::string::npos) << world << " " << task << ": " << r.output;
    }
  }
}

TEST(Render, ASetOptionReachesTheWorld) {
  const auto out = (scratchDir("render") / "x.png").string();
  // A posture that hides the gripper below the frame, then a key that does not exist.
  const RunResult moved = runPanelsim("render --task hotstab --set 'tasks.hotstab.initial_posture={1: 0.3}' --out " + out);
  ASSERT_EQ(moved.status, 0) << moved.output;
  EXPECT_EQ(moved.output.find("gripper"), std::string::npos) << moved.output;
  const RunResult typo = runPanelsim("render --set physics.capture_radiu=0.02 --out " + out);
  EXPECT_EQ(typo.status, 2) << typo.output;
  EXPECT_NE(typo.output.find("physics.capture_radiu: unknown key"), std::string::npos) << typo.output;
  const RunResult malformed = runPanelsim("render --set capture_radius --out " + out);
  EXPECT_EQ(malformed.status, 2) << malformed.output;
  EXPECT_NE(malformed.output.find("expected KEY=VALUE"), std::string::npos) << malformed.output;
}

TEST(Render, AtATimeRendersTheSimulatedWorldThen) {
  // At 12 s the valve is being turned: the wrist has rolled the gripper marker out of sight.
  const auto out = scratchDir("render") / "at.png";
  std::filesystem::remove(out);
  const RunResult r = runPanelsim("render --task valve --at 12 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("at t = 12.0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("gripper"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  const RunResult still = runPanelsim("render --task both --out " + out.string());
  EXPECT_EQ(still.status, 2) << still.output;
  const RunResult negative = runPanelsim("render --at -2 --out " + out.string());
  EXPECT_EQ(negative.status, 2) << negative.output;
  EXPECT_NE(negative.output.find("--at: must be a simulated time >= 0 s, got '-2'"), std::string::npos) << negative.output;
}

TEST(Render, AnUnknownCameraIsBadInput) {
  const RunResult r = runPanelsim("render --camera nope --out " + (scratchDir("render") / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no camera named 'nope'"), std::string::npos) << r.output;
}
