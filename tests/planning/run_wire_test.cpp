#include "planning/run_wire.hpp"

#include <gtest/gtest.h>

using namespace panelsim;

namespace {

planning::PlannerRun sampleRun() {
  planning::PlannerRun r;
  r.properties = {{"time REAL", "0.25"}, {"solved BOOLEAN", "1"}, {"odd; key, with\nbreaks", ""}, {"binary", std::string("a\0b:9", 5)}};
  r.progress = {{{"time REAL", "0.05"}, {"best cost REAL", "inf"}}, {}, {{"time REAL", "0.1"}}};
  return r;
}

void expectSame(const planning::PlannerRun& a, const planning::PlannerRun& b) {
  EXPECT_EQ(a.properties, b.properties);
  EXPECT_EQ(a.progress, b.progress);
  EXPECT_EQ(a.crash, b.crash);
}

}  // namespace

TEST(RunWire, RunsComeBackAsTheyWentWhateverTheirBytes) {
  planning::PlannerRun crashed;
  crashed.crash = "threw: 12:34";
  std::string buffer = planning::encodeRun(0, sampleRun()) + planning::encodeRun(7, crashed);
  const auto runs = planning::takeRuns(buffer);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 0);
  expectSame(runs[0].second, sampleRun());
  EXPECT_EQ(runs[1].first, 7);
  expectSame(runs[1].second, crashed);
  EXPECT_TRUE(buffer.empty());
}

TEST(RunWire, APartialMessageWaitsForTheRest) {
  const std::string message = planning::encodeRun(3, sampleRun());
  std::string buffer;
  for (std::size_t i = 0; i + 1 < message.size(); ++i) {
    buffer += message[i];
    ASSERT_TRUE(planning::takeRuns(buffer).empty()) << "after " << i + 1 << " bytes";
  }
  buffer += message.back();
  const auto runs = planning::takeRuns(buffer);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].first, 3);
  expectSame(runs[0].second, sampleRun());
}

TEST(RunWire, BytesThatAreNoMessageAreAnError) {
  std::string garbage = "abc\nxyz";
  EXPECT_THROW(planning::takeRuns(garbage), std::runtime_error);
  std::string truncatedField = "4\n9:ab";
  EXPECT_THROW(planning::takeRuns(truncatedField), std::runtime_error);
}
