#include "planning/planner_run.hpp"

#include <gtest/gtest.h>

#include "planning/ompl_session.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

planning::PlannerRun runOnce(const std::string& type, std::uint64_t seed, double maxTime) {
  const planning::OmplSession session(seed);
  planning::RunLimits limits;
  limits.maxTime = maxTime;
  return planning::runPlanner(test::valveApproach(test::tankModel()), planning::plannerOfType(type), limits);
}

}  // namespace

TEST(PlannerRun, RecordsWhatOmplsBenchmarkRecords) {
  const auto run = runOnce("RRTConnect", 5, 5.0);
  EXPECT_TRUE(run.crash.empty());
  for (const char* key : {"time REAL", "memory REAL", "status ENUM", "solved BOOLEAN", "valid segment fraction REAL",
                          "approximate solution BOOLEAN", "solution difference REAL", "solution length REAL", "solution smoothness REAL",
                          "solution clearance REAL", "solution segments INTEGER", "correct solution BOOLEAN", "correct solution strict BOOLEAN",
                          "simplification time REAL", "simplified solution length REAL", "simplified solution smoothness REAL",
                          "simplified solution clearance REAL", "simplified solution segments INTEGER", "simplified correct solution BOOLEAN",
                          "simplified correct solution strict BOOLEAN", "graph states INTEGER", "graph motions INTEGER"}) {
    EXPECT_EQ(run.properties.count(key), 1u) << key;
  }
  EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1");
  EXPECT_EQ(run.properties.at("status ENUM"), std::to_string(static_cast<int>(ompl::base::PlannerStatus::EXACT_SOLUTION)));
  EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
  EXPECT_EQ(run.properties.at("simplified correct solution BOOLEAN"), "1");
  EXPECT_LE(std::stod(run.properties.at("simplified solution length REAL")), std::stod(run.properties.at("solution length REAL")) + 1e-9);
  EXPECT_GT(std::stoi(run.properties.at("graph states INTEGER")), 1);
  EXPECT_TRUE(run.progress.empty());  // RRTConnect declares no progress property
}

TEST(PlannerRun, TheSameSeedGivesTheSameRun) {
  const auto a = runOnce("RRTConnect", 9, 5.0), b = runOnce("RRTConnect", 9, 5.0);
  for (const char* key : {"solution length REAL", "simplified solution length REAL", "graph states INTEGER", "simplified solution clearance REAL"})
    EXPECT_EQ(a.properties.at(key), b.properties.at(key)) << key;
}

TEST(PlannerRun, AnOptimisingPlannerHasItsProgressSampled) {
  const auto run = runOnce("RRTstar", 2, 0.3);
  ASSERT_FALSE(run.progress.empty());
  for (const auto& sample : run.progress) {
    EXPECT_EQ(sample.count("time REAL"), 1u);
    EXPECT_EQ(sample.count("best cost REAL"), 1u);
  }
}

TEST(PlannerRun, ACrashedRunIsRecordedAsOmplsCrash) {
  const auto run = planning::crashedRun(0.125, "killed by signal 11 (Segmentation fault)", 11);
  EXPECT_EQ(run.crash, "killed by signal 11 (Segmentation fault)");
  EXPECT_EQ(run.properties.at("status ENUM"), std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH)));
  EXPECT_EQ(run.properties.at("solved BOOLEAN"), "0");
  EXPECT_EQ(run.properties.at("crash signal INTEGER"), "11");
  EXPECT_DOUBLE_EQ(std::stod(run.properties.at("time REAL")), 0.125);
  EXPECT_EQ(planning::crashedRun(1.0, "threw: x", 0).properties.count("crash signal INTEGER"), 0u);
}
