#include "planning/benchmark.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/support.hpp"
#include "planning/test_planners.hpp"

using namespace panelsim;

namespace {

// The first approach problem (the valve's initial → pre-manipulation) alone: enough to compare.
std::vector<planning::BenchmarkProblem> valveProblem() {
  return {planning::approachBenchmarkProblems(test::tankModel(), test::tankModel()).front()};
}

std::vector<planning::RunRecord> bench(const std::vector<std::string>& types, int runs, const std::string& out,
                                       std::vector<std::string>* progress = nullptr) {
  test::registerTestPlanners();
  std::vector<planning::PlannerSpec> specs;
  for (const auto& t : types) specs.push_back(planning::plannerOfType(t));
  planning::BenchmarkOptions options;
  options.runs = runs;
  options.timeLimit = 2.0;  // the planners compared here stop at their first solution
  options.seed = 11;
  return planning::runBenchmark(valveProblem(), specs, options, test::scratchDir(out),
                                [&](const std::string& line) { if (progress) progress->push_back(line); });
}

std::vector<planning::RunRecord> of(const std::vector<planning::RunRecord>& runs, const std::string& planner) {
  std::vector<planning::RunRecord> out;
  for (const auto& r : runs)
    if (r.planner == planner) out.push_back(r);
  return out;
}

}  // namespace

TEST(Benchmark, APlannerThatCrashesIsRecordedAndTheOthersComplete) {
  std::vector<std::string> progress;
  const auto runs = bench({"RRTConnect", "SegfaultingRRTConnect", "KPIECE1"}, 3, "benchmark_crash", &progress);
  ASSERT_EQ(runs.size(), 9u);
  const auto crashing = of(runs, "SegfaultingRRTConnect");
  ASSERT_EQ(crashing.size(), 3u);
  EXPECT_EQ(crashing[0].status, "solved");
  EXPECT_EQ(crashing[1].status, "crashed");
  EXPECT_FALSE(crashing[1].solved);
  // Sanitizers catch the signal themselves, report and exit: a crash all the same.
  EXPECT_TRUE(crashing[1].crash == "killed by signal 11 (Segmentation fault)" || crashing[1].crash.rfind("exited with status", 0) == 0)
      << crashing[1].crash;
  EXPECT_TRUE(std::isnan(crashing[1].length));
  EXPECT_EQ(crashing[2].status, "solved");  // a new process goes on after the crash
  for (const char* planner : {"RRTConnect", "KPIECE1"}) {
    for (const auto& r : of(runs, planner)) {
      EXPECT_EQ(r.status, "solved") << planner << " run " << r.run;
      EXPECT_TRUE(r.crash.empty());
    }
  }
  bool said = false;
  for (const auto& line : progress) said = said || line.find("SegfaultingRRTConnect run 2/3 crashed: ") != std::string::npos;
  EXPECT_TRUE(said) << "no progress line says the run crashed";

  const std::string log = test::readText(test::scratchDir("benchmark_crash") / "valve_pre_manipulation.log");
  EXPECT_NE(log.find("geometric_SegfaultingRRTConnect"), std::string::npos);
  EXPECT_NE(log.find("crash signal INTEGER"), std::string::npos);
}

TEST(Benchmark, ARunsResultsDoNotDependOnThePlannersBeforeIt) {
  const auto alone = of(bench({"RRTConnect"}, 3, "benchmark_alone"), "RRTConnect");
  const auto among = of(bench({"KPIECE1", "RRT", "RRTConnect"}, 3, "benchmark_among"), "RRTConnect");
  ASSERT_EQ(alone.size(), 3u);
  ASSERT_EQ(among.size(), 3u);
  for (std::size_t i = 0; i < alone.size(); ++i) {
    ASSERT_TRUE(alone[i].solved);
    EXPECT_EQ(alone[i].length, among[i].length) << "run " << i;
    EXPECT_EQ(alone[i].simplifiedLength, among[i].simplifiedLength) << "run " << i;
    EXPECT_EQ(alone[i].clearance, among[i].clearance) << "run " << i;
  }
  EXPECT_NE(alone[0].length, alone[1].length);  // each run has a seed of its own
}
