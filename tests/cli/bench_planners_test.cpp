#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool haveProgram(const std::string& name) { return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0; }

}  // namespace

TEST(BenchPlanners, WritesLogsCsvTableAndPlotsThatOmplReads) {
  const auto dir = scratchDir("bench_planners");
  std::filesystem::remove_all(dir / "out");
  const auto set = writeFile(dir / "two.yaml", "planners:\n  RRTConnect: {}\n  fast_kpiece: {planner: KPIECE1, range: 0.7}\n");
  const RunResult r = runPanelsim("bench-planners --planners " + set.string() + " --runs 2 --time 0.1 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fast_kpiece run 2/2"), std::string::npos) << "progress lines: " << r.output;
  const char* problems[] = {"valve_pre_manipulation", "valve_manipulation", "hotstab_pre_manipulation", "hotstab_manipulation",
                            "obstacle_valve_pre_manipulation"};
  for (const char* p : problems) EXPECT_TRUE(std::filesystem::exists(dir / "out" / (std::string(p) + ".log"))) << p;
  const std::string csv = slurp(dir / "out" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 * 2 * 2) << csv;
  const std::string md = slurp(dir / "out" / "summary.md");
  for (const char* text : {"| planner | success % | time median (ms) | time p90 (ms) | length (rad) | clearance (m) | simplified length (rad) |",
                           "## tank_obstacle valve: initial → pre_manipulation", "| fast_kpiece |"}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "tank_obstacle_valve_initial_pre_manipulation.png"));
  }

  if (!haveProgram("ompl_benchmark_statistics")) GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  std::string logs;
  for (const char* p : problems) logs += " " + (dir / "out" / (std::string(p) + ".log")).string();
  const auto db = dir / "out" / "benchmark.db";
  ASSERT_EQ(std::system(("ompl_benchmark_statistics" + logs + " -d " + db.string() + " > /dev/null 2>&1").c_str()), 0);
  // The database holds every run of every experiment.
  const std::string query = "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + db.string() +
                            "'); print(c.execute('select count(*) from runs').fetchone()[0], c.execute('select count(*) from experiments').fetchone()[0])\"";
  FILE* pipe = popen(query.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[64] = {0};
  ASSERT_NE(fgets(line, sizeof line, pipe), nullptr);
  pclose(pipe);
  EXPECT_EQ(std::string(line), "20 5\n");
}

TEST(BenchPlanners, ABadPlannerSetIsALocatedError) {
  const auto set = writeFile(scratchDir("bench_bad") / "bad.yaml", "planners:\n  RRT:\n    goal_bais: 0.1\n");
  const RunResult r = runPanelsim("bench-planners --planners " + set.string() + " --runs 1 --time 0.1 --out " + (scratchDir("bench_bad") / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: " + set.string() + ":3: planners.RRT.goal_bais: unknown parameter of RRT"), std::string::npos) << r.output;
}
