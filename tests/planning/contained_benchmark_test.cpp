#include "planning/contained_benchmark.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "planning/ompl_session.hpp"
#include "planning/ompl_setup.hpp"
#include "planning/support.hpp"
#include "planning/test_planners.hpp"

using namespace panelsim;
using Benchmark = ompl::tools::Benchmark;

namespace {

struct Ran {
  Benchmark::CompleteExperiment experiment;
  std::vector<std::vector<std::string>> crashes;
  std::string log;
};

Ran runContained(const std::vector<std::string>& types, unsigned runs, double time) {
  test::registerTestPlanners();
  const auto problem = test::valveApproach(test::tankModel());
  std::shared_ptr<ompl::geometric::SimpleSetup> setup;
  {
    const planning::OmplSession session(1);
    setup = planning::makeSetup(problem);
  }
  std::vector<planning::PlannerSpec> specs;
  for (const auto& t : types) specs.push_back(planning::plannerOfType(t));
  planning::ContainedBenchmark benchmark(*setup, problem, specs, {"valve_pre_manipulation", 4, 30.0, nullptr});
  Benchmark::Request request(time, 4096.0, runs);
  benchmark.benchmark(request);
  std::ostringstream log;
  benchmark.saveResultsToStream(log);
  return {benchmark.getRecordedExperimentData(), benchmark.crashes(), log.str()};
}

bool haveStatistics() { return std::system("test -x /usr/bin/ompl_benchmark_statistics") == 0; }

// One number from the SQLite database, by /usr/bin/python3's sqlite3.
std::string query(const std::filesystem::path& db, const std::string& sql) {
  const std::string command = "/usr/bin/python3 -c \"import sqlite3; print(sqlite3.connect('" + db.string() + "').execute('" + sql +
                              "').fetchone()[0])\"";
  FILE* pipe = popen(command.c_str(), "r");
  char line[256] = {0};
  const bool read = pipe && fgets(line, sizeof line, pipe);
  if (pipe) pclose(pipe);
  std::string out = read ? line : "";
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace

TEST(ContainedBenchmark, FillsOmplsExperimentAsItsOwnLoopWould) {
  const Ran ran = runContained({"RRTConnect", "RRTstar"}, 2, 0.1);
  const auto& e = ran.experiment;
  EXPECT_EQ(e.name, test::valveApproach(test::tankModel()).name);
  EXPECT_EQ(e.runCount, 2u);
  EXPECT_DOUBLE_EQ(e.maxTime, 0.1);
  EXPECT_EQ(e.seed, 4u);
  EXPECT_FALSE(e.host.empty());
  EXPECT_NE(e.setupInfo.find("Properties of benchmarked planners"), std::string::npos);
  ASSERT_EQ(e.planners.size(), 2u);
  EXPECT_EQ(e.planners[0].name, "geometric_RRTConnect");
  EXPECT_EQ(e.planners[1].name, "geometric_RRTstar");
  EXPECT_EQ(e.planners[0].common.count("range"), 1u);
  for (const auto& p : e.planners) EXPECT_EQ(p.runs.size(), 2u) << p.name;
  // RRTConnect declares no progress property: no progress section. RRT*: sorted names with the
  // time, one series per run.
  EXPECT_TRUE(e.planners[0].progressPropertyNames.empty());
  EXPECT_TRUE(e.planners[0].runsProgressData.empty());
  const auto& names = e.planners[1].progressPropertyNames;
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_NE(std::find(names.begin(), names.end(), "time REAL"), names.end());
  ASSERT_EQ(e.planners[1].runsProgressData.size(), 2u);
  for (const auto& series : e.planners[1].runsProgressData) {
    ASSERT_FALSE(series.empty());
    for (const auto& sample : series) {
      std::vector<std::string> keys;
      for (const auto& [key, value] : sample) keys.push_back(key);
      EXPECT_EQ(keys, names);
    }
  }
  EXPECT_EQ(ran.crashes, (std::vector<std::vector<std::string>>{{"", ""}, {"", ""}}));
}

TEST(ContainedBenchmark, ACrashedRunIsCrashInTheLogAndTheLogStillLoads) {
  const Ran ran = runContained({"AbortingRRTstar", "RRTConnect"}, 3, 0.1);
  const auto& aborting = ran.experiment.planners[0];
  ASSERT_EQ(aborting.runs.size(), 3u);
  const std::string crash = std::to_string(static_cast<int>(ompl::base::PlannerStatus::CRASH));
  EXPECT_NE(aborting.runs[0].at("status ENUM"), crash);
  EXPECT_EQ(aborting.runs[1].at("status ENUM"), crash);
  EXPECT_EQ(aborting.runs[1].at("crash signal INTEGER"), "6");
  EXPECT_NE(aborting.runs[2].at("status ENUM"), crash);
  ASSERT_EQ(aborting.runsProgressData.size(), 3u);  // an empty series for the crashed run
  EXPECT_TRUE(aborting.runsProgressData[1].empty());
  EXPECT_EQ(ran.crashes[0], (std::vector<std::string>{"", "killed by signal 6 (Aborted)", ""}));
  EXPECT_EQ(ran.crashes[1], (std::vector<std::string>{"", "", ""}));

  if (!haveStatistics()) GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  const auto dir = test::scratchDir("contained_benchmark");
  std::ofstream(dir / "crash.log") << ran.log;
  std::filesystem::remove(dir / "crash.db");
  ASSERT_EQ(std::system(("/usr/bin/ompl_benchmark_statistics " + (dir / "crash.log").string() + " -d " + (dir / "crash.db").string() +
                         " > /dev/null 2>&1").c_str()),
            0);
  EXPECT_EQ(query(dir / "crash.db", "select count(*) from runs"), "6");
  EXPECT_EQ(query(dir / "crash.db", "select count(*) from runs where status = " + crash), "1");
  EXPECT_EQ(query(dir / "crash.db", "select crash_signal from runs where status = " + crash), "6");
  // Progress rows belong to the two runs that ended, none to the crashed one.
  EXPECT_EQ(query(dir / "crash.db", "select count(distinct runid) from progress"), "2");
  EXPECT_EQ(query(dir / "crash.db", "select count(*) from progress join runs on progress.runid = runs.id where runs.status = " + crash), "0");
}

TEST(ContainedBenchmark, RunSeedsDependOnEveryPart) {
  const auto s = planning::runSeed(1, "valve", "RRT", 0);
  EXPECT_EQ(s, planning::runSeed(1, "valve", "RRT", 0));
  EXPECT_NE(s, planning::runSeed(2, "valve", "RRT", 0));
  EXPECT_NE(s, planning::runSeed(1, "hotstab", "RRT", 0));
  EXPECT_NE(s, planning::runSeed(1, "valve", "RRTConnect", 0));
  EXPECT_NE(s, planning::runSeed(1, "valve", "RRT", 1));
}
