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

TEST(Render, AnUnknownCameraIsBadInput) {
  const RunResult r = runPanelsim("render --camera nope --out " + (scratchDir("render") / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no camera named 'nope'"), std::string::npos) << r.output;
}
