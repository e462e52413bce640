// panelsim edge on the built binary, and the factor ranking of a study whose outcome one factor
// decides: tests/data/reach, where the panel's distance takes the valve out of the arm's reach.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

const std::string kReach = std::string(PANELSIM_SOURCE_DIR) + "/tests/data/reach/study.yaml";

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(Edge, BadInputIsALocatedErrorWithStatusTwo) {
  const auto out = scratchDir("edge_bad").string();
  const auto refused = [&](const std::string& options, const std::string& message) {
    const RunResult r = runPanelsim("edge " + kReach + " " + options + " --out " + out);
    EXPECT_EQ(r.status, 2) << options;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  };
  refused("--factor panel.valve.mass --success 0.9",
          "tests/data/reach/study.yaml: --factor: 'panel.valve.mass' is not a factor of this study (its factors: panel.pose.xyz.0");
  refused("--factor panel.pose.xyz.0 --success 1.5", "--success: must lie strictly between 0 and 1, got 1.5");
  refused("--factor panel.pose.xyz.0 --success 0.9 --task hotstab", "--task: the study does not run the hotstab task");
  refused("--factor panel.pose.xyz.0 --success 0.9 --range 1.3", "--range: '1.3' is not lo:hi");
  refused("--factor controller.relocate_socket --success 0.9", "study.yaml:13: factors.controller.relocate_socket: 'true' is not a number");
  refused("--factor panel.pose.xyz.0 --success 0.9 --width 0",
          "--width: must be a positive number (an interval width in the factor's unit), got 0");
  refused("--factor panel.pose.xyz.0 --success 0.9 --width narrow", "--width = narrow");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out) / "trials.csv")) << "no trial ran";
}

// The panel's distance alone decides; the three other factors do nothing to the valve.
TEST(Edge, TheRankingPutsTheDecidingFactorFirstAndEdgeBracketsItsThreshold) {
  const auto dir = scratchDir("edge_reach");
  std::filesystem::remove_all(dir);
  RunResult r = runPanelsim("study " + kReach + " --trials 24 --threads 2 --out " + (dir / "study").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json ranking = readJson(dir / "study" / "summary.json")["ranking"]["success"][0];
  ASSERT_EQ(ranking["task"], "valve");
  ASSERT_FALSE(ranking.contains("note")) << ranking["note"];
  const auto& factors = ranking["factors"];
  ASSERT_EQ(factors.size(), 4u);
  EXPECT_EQ(factors[0]["factor"], "panel.pose.xyz.0");
  EXPECT_LT(factors[0]["effects"][0]["ci95"][1].get<double>(), 0.0) << "moving the panel away makes the valve fail";
  for (std::size_t f = 1; f < factors.size(); ++f)
    for (const auto& e : factors[f]["effects"]) {
      EXPECT_LE(e["ci95"][0].get<double>(), 0.0) << factors[f]["factor"];
      EXPECT_GE(e["ci95"][1].get<double>(), 0.0) << factors[f]["factor"];
    }

  // The servo stops reaching the manipulation waypoint between 1.137 and 1.139 m (one trial at
  // each tells: the world has no randomness).
  r = runPanelsim("edge " + kReach + " --factor panel.pose.xyz.0 --success 0.9 --trials 12 --threads 2 --out " + (dir / "edge").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("edge: 12/12 trials"), std::string::npos) << r.output;
  const nlohmann::json edge = readJson(dir / "edge" / "edge.json");
  EXPECT_EQ(edge["trials"], 12);
  EXPECT_EQ(edge["direction"], "falling");
  EXPECT_LE(edge["crossing"]["ci95"][0].get<double>(), 1.137);
  EXPECT_GE(edge["crossing"]["ci95"][1].get<double>(), 1.139);
  EXPECT_EQ(edge["batches"].size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir / "edge" / "edge.md"));
}
