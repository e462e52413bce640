#include "study/summary.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "study/study_support.hpp"
#include "study/summary_json.hpp"
#include "study/summary_markdown.hpp"

using namespace panelsim;

TEST(FailureReasons, ThoseDifferingInTheirNumbersAreOneWithRanges) {
  EXPECT_EQ(study::reasonPattern("still 2.0 cm away (believed): not done within 30 s"), "still # cm away (believed): not done within # s");
  EXPECT_EQ(study::reasonPattern("at -1.5 rad"), "at # rad");
  EXPECT_EQ(study::joinReasons({"still 2.0 cm away: 30 s", "still 3.1 cm away: 30 s", "still 0.4 cm away: 30 s"}), "still 0.4–3.1 cm away: 30 s");
  EXPECT_EQ(study::joinReasons({"the marker was not seen"}), "the marker was not seen");
}

namespace {

void writeFolder(const std::filesystem::path& dir, const std::string& factorsJson, const std::string& header, const std::vector<std::string>& rows) {
  std::ofstream(dir / "study.json") << R"({"name": "t", "study_hash": "0", "study_file": "x", "trials": )" << rows.size()
                                    << R"(, "shard": 1, "shard_count": 1, "factors": )" << factorsJson << "}\n";
  std::ofstream csv(dir / "trials.csv");
  csv << header << "\n";
  for (const auto& r : rows) csv << r << "\n";
}

std::string row(int index, const std::string& offset, const std::string& vkc, bool ok, const std::string& reason = "") {
  return std::to_string(index) + ",1," + offset + "," + vkc + "," + (ok ? "ok" : "failed") + ",," + (ok ? "1,," : "0,reach_manipulation,") +
         reason + ",10,0.005,0.004,,,,,,,10,1.0";
}

}  // namespace

TEST(Summary, LevelsInNumericOrderAndSplitByTheController) {
  const auto dir = test::freshDir("summary_split");
  const std::string header =
      "index,seed,arm.encoders.offset,controller.visual_kinematic_controller,status,error,valve_success,valve_failed_phase,valve_reason,"
      "valve_duration_s,valve_ee_error_m,valve_target_error_m,hotstab_success,hotstab_failed_phase,hotstab_reason,hotstab_duration_s,"
      "hotstab_ee_error_m,hotstab_target_error_m,simulated_time_s,wall_time_s";
  writeFolder(dir, R"([{"key": "arm.encoders.offset", "distribution": "levels"}, {"key": "controller.visual_kinematic_controller", "distribution": "levels"}])",
              header,
              {row(0, "0", "true", true), row(1, "10deg", "true", true), row(2, "5deg", "true", true), row(3, "0", "false", true),
               row(4, "10deg", "false", false, "still 2.0 cm away"), row(5, "5deg", "false", false, "still 3.1 cm away")});
  study::writeSummary(dir);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const auto& levels = s["factors"]["arm.encoders.offset"]["levels"];
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0]["level"], "0");
  EXPECT_EQ(levels[1]["level"], "5deg");
  EXPECT_EQ(levels[2]["level"], "10deg");
  const auto& by = s["factors"]["arm.encoders.offset"]["by"];
  EXPECT_EQ(by["factor"], "controller.visual_kinematic_controller");
  ASSERT_EQ(by["groups"].size(), 2u);
  EXPECT_EQ(by["groups"][0]["value"], "true");
  EXPECT_EQ(by["groups"][0]["levels"][2]["rate"], 1.0);
  EXPECT_EQ(by["groups"][1]["levels"][2]["rate"], 0.0);
  EXPECT_FALSE(s["factors"]["controller.visual_kinematic_controller"].contains("by"));
  // The ranking of six trials: the controller off fails every trial with an offset, a separation
  // that rests on the controller; six trials bound no effect away from zero.
  const auto& ranking = s["ranking"]["success"];
  ASSERT_EQ(ranking.size(), 1u);
  EXPECT_EQ(ranking[0]["task"], "valve");
  ASSERT_EQ(ranking[0]["factors"].size(), 2u);
  for (const auto& f : ranking[0]["factors"]) {
    if (f["factor"] == "controller.visual_kinematic_controller") {
      EXPECT_TRUE(f["effects"][0]["separated"].get<bool>());
    }
    for (const auto& e : f["effects"]) {
      EXPECT_LT(e["ci95"][0].get<double>(), 0.0);
      EXPECT_GT(e["ci95"][1].get<double>(), 0.0);
    }
  }
  ASSERT_EQ(s["failures"].size(), 1u);
  EXPECT_EQ(s["failures"][0]["count"], 2);
  EXPECT_EQ(s["failures"][0]["reason"], "still 2.0–3.1 cm away");
}

TEST(Summary, TheHotStabsInsertionForcePerLevelWhereTheRowsHaveIt) {
  const auto dir = test::freshDir("summary_insertion_force");
  const std::string header =
      "index,seed,physics.socket,status,error,valve_success,valve_failed_phase,valve_reason,valve_duration_s,valve_ee_error_m,"
      "valve_target_error_m,hotstab_success,hotstab_failed_phase,hotstab_reason,hotstab_duration_s,hotstab_ee_error_m,"
      "hotstab_target_error_m,hotstab_insertion_force_n,simulated_time_s,wall_time_s";
  const auto hotstab = [](int index, const std::string& socket, double force) {
    return std::to_string(index) + ",1," + socket + ",ok,,,,,,,,1,,,30,0.005,0.004," + std::to_string(force) + ",30,1.0";
  };
  writeFolder(dir, R"([{"key": "physics.socket", "distribution": "levels"}])", header,
              {hotstab(0, "capture", 10.0), hotstab(1, "contact", 40.0), hotstab(2, "capture", 12.0), hotstab(3, "contact", 60.0)});
  study::writeSummary(dir);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks"]["hotstab"]["insertion_force_n"]["max"], 60.0);
  const auto& levels = s["factors"]["physics.socket"]["levels"];
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0]["level"], "capture");
  EXPECT_DOUBLE_EQ(levels[0]["tasks"]["hotstab"]["insertion_force_n"]["mean"].get<double>(), 11.0);
  EXPECT_DOUBLE_EQ(levels[1]["tasks"]["hotstab"]["insertion_force_n"]["mean"].get<double>(), 50.0);
  std::ifstream md(dir / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Hot-stab insertion force"), std::string::npos);
  EXPECT_NE(text.find("hotstab insertion force median (N)"), std::string::npos);
}

// Two ways to the same summary: each shipped study's summary.json and summary.md were written by
// `panelsim study`; aggregating its rows again gives the same text.
TEST(Summary, EachShippedStudysSummaryIsWhatItsRowsGive) {
  int studies = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "results")) {
    const auto dir = entry.path();
    if (!std::filesystem::exists(dir / "summary.json") || !std::filesystem::exists(dir / "trials.csv")) continue;
    ++studies;
    // The replay commands name the folder as the study's command line did.
    const study::StudySummary s = study::summarize(study::readMeta(dir / "study.json"), study::readTrials(dir / "trials.csv"),
                                                   std::filesystem::path("results") / dir.filename());
    std::ifstream json(dir / "summary.json"), md(dir / "summary.md");
    const std::string shippedJson((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
    const std::string shippedMd((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
    EXPECT_EQ(study::summaryJson(s).dump(2) + "\n", shippedJson) << dir;
    EXPECT_EQ(study::summaryMarkdown(s), shippedMd) << dir;
  }
  EXPECT_GE(studies, 4);
}

TEST(Summary, ATrialThatThrewFailsEveryTaskTheStudyRan) {
  const auto dir = test::freshDir("summary_error");
  const std::string header =
      "index,seed,status,error,valve_success,valve_failed_phase,valve_reason,valve_duration_s,valve_ee_error_m,valve_target_error_m,"
      "hotstab_success,hotstab_failed_phase,hotstab_reason,hotstab_duration_s,hotstab_ee_error_m,hotstab_target_error_m,"
      "hotstab_insertion_force_n,simulated_time_s,wall_time_s";
  writeFolder(dir, "[]", header,
              {"0,1,ok,,1,,,10,0.005,0.004,1,,,30,0.006,0.003,80,40,1.0", "1,2,error,\"loading: no such file, 3 tries\",,,,,,,,,,,,,,,0.1"});
  const study::StudySummary s = study::summarize(study::readMeta(dir / "study.json"), study::readTrials(dir / "trials.csv"), dir);
  ASSERT_EQ(s.tasks, (std::vector<std::string>{"valve", "hotstab"}));
  EXPECT_EQ(s.overall.trials.n, 2);
  for (const study::TaskSummary& t : s.overall.tasks) {
    EXPECT_EQ(t.success.n, 2) << t.task;
    EXPECT_EQ(t.success.successes, 1) << t.task;
    EXPECT_EQ(t.eeError.n, 1) << t.task;
  }
  ASSERT_TRUE(s.overall.tasks[1].insertionForce.has_value());
  EXPECT_EQ(s.overall.tasks[1].insertionForce->max, 80.0);
  EXPECT_FALSE(s.overall.tasks[0].insertionForce.has_value());
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_EQ(s.failures[0].task, "-");
  EXPECT_EQ(s.failures[0].phase, "error");
  EXPECT_EQ(s.failures[0].reason, "loading: no such file, 3 tries");
  EXPECT_EQ(s.failures[0].trials, (std::vector<std::uint64_t>{1}));
  EXPECT_TRUE(s.factors.empty());
}
