#include "study/summary_json.hpp"

#include <gtest/gtest.h>

using namespace panelsim;

namespace {

// One valve-and-hot-stab level, the hot-stab's forces unmeasured and its errors missing.
study::StudySummary oneLevel() {
  study::StudySummary s;
  s.name = "t";
  s.trials = 4;
  s.statuses = {{"ok", 3}, {"failed", 1}};
  s.tasks = {"valve", "hotstab"};
  s.overall.trials = study::rateOf(3, 4);
  s.overall.tasks = {{"valve", study::rateOf(4, 4), study::spreadOf({0.001, 0.002, 0.003, 0.004}), study::spreadOf({}), std::nullopt},
                     {"hotstab", study::rateOf(3, 4), study::spreadOf({}), study::spreadOf({}), study::spreadOf({})}};
  study::Level level;
  level.bin = std::make_pair(0.0, 0.2);
  level.outcome = s.overall;
  s.factors.push_back({"current.speed", "uniform", {level}, std::nullopt});
  return s;
}

}  // namespace

TEST(SummaryJson, RatesSpreadsAndLevelsAsPlotStudyReadsThem) {
  const nlohmann::json j = study::summaryJson(oneLevel());
  EXPECT_EQ(j["overall"]["n"], 4);
  EXPECT_EQ(j["overall"]["successes"], 3);
  EXPECT_DOUBLE_EQ(j["overall"]["rate"].get<double>(), 0.75);
  EXPECT_FALSE(j["overall"].contains("tasks"));  // the tasks stand beside it
  EXPECT_DOUBLE_EQ(j["tasks"]["valve"]["ee_error_m"]["median"].get<double>(), 0.0025);
  EXPECT_DOUBLE_EQ(j["tasks"]["valve"]["ee_error_m"]["max"].get<double>(), 0.004);
  EXPECT_EQ(j["tasks"]["valve"]["target_error_m"], nlohmann::json({{"n", 0}}));  // an empty sample has its size only
  EXPECT_FALSE(j["tasks"]["valve"].contains("insertion_force_n"));
  EXPECT_EQ(j["tasks"]["hotstab"]["insertion_force_n"], nlohmann::json({{"n", 0}}));
  const nlohmann::json& level = j["factors"]["current.speed"]["levels"][0];
  EXPECT_EQ(level["bin"], nlohmann::json({0.0, 0.2}));
  EXPECT_FALSE(level.contains("level"));
  EXPECT_EQ(level["tasks"]["hotstab"]["successes"], 3);
  EXPECT_FALSE(j["factors"]["current.speed"].contains("by"));
  EXPECT_EQ(j["failures"], nlohmann::json::array());
  EXPECT_EQ(j["status"]["failed"], 1);
}

TEST(SummaryJson, FactorsPerControllerSettingAndFailureClasses) {
  study::StudySummary s = oneLevel();
  s.factors[0].byController = std::vector<study::FactorSummary::Group>{{"true", s.factors[0].levels}, {"false", {}}};
  s.failures.push_back({"hotstab", "plug", "jammed 2–10 cm short", {5, 9}, "build/panelsim run --from d --trial 5 --out d/replays/trial-5"});
  const nlohmann::json j = study::summaryJson(s);
  const nlohmann::json& by = j["factors"]["current.speed"]["by"];
  EXPECT_EQ(by["factor"], study::kSplitFactor);
  ASSERT_EQ(by["groups"].size(), 2u);
  EXPECT_EQ(by["groups"][1]["value"], "false");
  EXPECT_EQ(by["groups"][1]["levels"], nlohmann::json::array());
  EXPECT_EQ(j["failures"][0]["count"], 2);
  EXPECT_EQ(j["failures"][0]["trials"], nlohmann::json({5, 9}));
  EXPECT_EQ(j["failures"][0]["reason"], "jammed 2–10 cm short");
}
