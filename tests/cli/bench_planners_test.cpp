#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli/run.hpp"

using namespace panelsim::test;

namespace {

bool haveProgram(const std::string& name) { return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0; }

const char* kProblems[] = {"valve_pre_manipulation", "valve_manipulation", "hotstab_pre_manipulation", "hotstab_manipulation",
                           "obstacle_valve_pre_manipulation"};

// Loads the logs of `problems` in `dir` into `dir`/benchmark.db with ompl_benchmark_statistics.
bool loadLogs(const std::filesystem::path& dir, const std::vector<std::string>& problems = {std::begin(kProblems), std::end(kProblems)}) {
  std::string logs;
  for (const auto& p : problems) logs += " " + (dir / (p + ".log")).string();
  std::filesystem::remove(dir / "benchmark.db");
  return std::system(("ompl_benchmark_statistics" + logs + " -d " + (dir / "benchmark.db").string() + " > /dev/null 2>&1").c_str()) == 0;
}

// What a query prints, by /usr/bin/python3's sqlite3: one line per row, the row's values joined by spaces.
std::string query(const std::filesystem::path& db, const std::string& sql) {
  const std::string command = "/usr/bin/python3 -c \"import sqlite3\nfor row in sqlite3.connect('" + db.string() + "').execute('" + sql +
                              "'): print(*row)\"";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  char line[512];
  while (fgets(line, sizeof line, pipe)) out += line;
  pclose(pipe);
  return out;
}

}  // namespace

TEST(BenchPlanners, WritesLogsCsvTableAndPlotsThatOmplReads) {
  const auto dir = scratchDir("bench_planners");
  std::filesystem::remove_all(dir / "out");
  const auto set = writeFile(dir / "two.yaml", "planners:\n  RRTConnect: {}\n  fast_kpiece: {planner: KPIECE1, range: 0.7}\n");
  const RunResult r = runPanelsim("bench-planners --planners " + set.string() + " --runs 2 --time 0.1 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fast_kpiece run 2/2"), std::string::npos) << "progress lines: " << r.output;
  for (const char* p : kProblems) EXPECT_TRUE(std::filesystem::exists(dir / "out" / (std::string(p) + ".log"))) << p;
  const std::string csv = readFile(dir / "out" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 * 2 * 2) << csv;
  const std::string md = readFile(dir / "out" / "summary.md");
  for (const char* text : {"| planner | success % | crashed | time median (ms) | time p90 (ms) | length (rad) | clearance (m) | simplified length (rad) |",
                           "## tank_obstacle valve: initial → pre_manipulation", "| fast_kpiece |", "None of the 20 runs crashed."}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "tank_obstacle_valve_initial_pre_manipulation.png"));
  }

  if (!haveProgram("ompl_benchmark_statistics")) GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  ASSERT_TRUE(loadLogs(dir / "out"));
  // The database holds every run of every experiment.
  EXPECT_EQ(query(dir / "out" / "benchmark.db", "select count(*), count(distinct experimentid) from runs"), "20 5\n");
}

TEST(BenchPlanners, TheDefaultSetRunsAndItsLogsLoadWithProgress) {
  const auto dir = scratchDir("bench_planners_default");
  std::filesystem::remove_all(dir / "out");
  const RunResult r = runPanelsim("bench-planners --runs 1 --time 0.1 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("crashed"), std::string::npos) << r.output;
  if (!haveProgram("ompl_benchmark_statistics")) GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  ASSERT_TRUE(loadLogs(dir / "out"));
  const auto db = dir / "out" / "benchmark.db";
  // Every planner of planners/default.yaml, in every experiment.
  EXPECT_EQ(query(db, "select name, count(*) from runs join plannerConfigs on runs.plannerid = plannerConfigs.id group by name order by name"),
            "geometric_BKPIECE1 5\ngeometric_EST 5\ngeometric_FMT 5\ngeometric_InformedRRTstar 5\ngeometric_KPIECE1 5\n"
            "geometric_LBKPIECE1 5\ngeometric_LazyPRM 5\ngeometric_PRM 5\ngeometric_PRMstar 5\ngeometric_RRT 5\n"
            "geometric_RRTConnect 5\ngeometric_RRTstar 5\ngeometric_SBL 5\ngeometric_STRIDE 5\ngeometric_kBITstar 5\n");
  // Progress rows for every run of the planners that declare progress properties.
  EXPECT_EQ(query(db, "select name, count(distinct runid) from progress join runs on progress.runid = runs.id join plannerConfigs on "
                      "runs.plannerid = plannerConfigs.id group by name order by name"),
            "geometric_InformedRRTstar 5\ngeometric_LazyPRM 5\ngeometric_PRM 5\ngeometric_PRMstar 5\ngeometric_RRTstar 5\n"
            "geometric_kBITstar 5\n");
}

TEST(BenchPlanners, ABadPlannerSetIsALocatedError) {
  const auto set = writeFile(scratchDir("bench_bad") / "bad.yaml", "planners:\n  RRT:\n    goal_bais: 0.1\n");
  const RunResult r = runPanelsim("bench-planners --planners " + set.string() + " --runs 1 --time 0.1 --out " + (scratchDir("bench_bad") / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: " + set.string() + ":3: planners.RRT.goal_bais: unknown parameter of RRT"), std::string::npos) << r.output;
}

TEST(BenchPlanners, AFamilyIsSampledBenchmarkedAndItsLogsLoad) {
  const auto dir = scratchDir("bench_planners_family");
  std::filesystem::remove_all(dir / "out");
  const auto set = writeFile(dir / "two.yaml", "planners:\n  RRTConnect: {}\n  fast_kpiece: {planner: KPIECE1, range: 0.7}\n");
  const std::string family = std::string(PANELSIM_SOURCE_DIR) + "/planners/families/cage.yaml";
  const RunResult r = runPanelsim("bench-planners --family " + family + " --problems 2 --planners " + set.string() +
                                  " --runs 2 --time 0.5 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("cage_001: valve_pre_manipulation, straight path"), std::string::npos) << r.output;
  const std::string problems = readFile(dir / "out" / "problems.csv");
  EXPECT_EQ(problems.rfind("slug,name,draw,approach,blocks,straight_length_rad,straight_clearance_m,straight_blocked,opening_m,", 0), 0u) << problems;
  EXPECT_EQ(std::count(problems.begin(), problems.end(), '\n'), 3) << problems;
  const std::string csv = readFile(dir / "out" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2) << csv;
  EXPECT_NE(csv.find("cage_001:valve_pre_manipulation,fast_kpiece,1,"), std::string::npos) << csv;
  const std::string md = readFile(dir / "out" / "summary.md");
  for (const char* text : {"# Planner comparison over the family cage", "## All problems (2 problems)",
                           "| planner | success % | crashed | time median (ms) | time p90 (ms) | simplified / straight length |",
                           "| fast_kpiece |", "## Opening ", "None of the 8 runs crashed."}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  // The same seed, the same problems.
  const RunResult again = runPanelsim("bench-planners --family " + family + " --problems 2 --planners " + set.string() +
                                      " --runs 1 --time 0.5 --out " + (dir / "again").string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(readFile(dir / "again" / "problems.csv"), problems);

  if (!haveProgram("ompl_benchmark_statistics")) GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  ASSERT_TRUE(loadLogs(dir / "out", {"cage_000", "cage_001"}));
  EXPECT_EQ(query(dir / "out" / "benchmark.db", "select count(*), count(distinct experimentid) from runs"), "8 2\n");
  EXPECT_EQ(query(dir / "out" / "benchmark.db", "select name from experiments order by name"),
            "cage_000:valve_pre_manipulation\ncage_001:valve_pre_manipulation\n");
}

TEST(BenchPlanners, ABadFamilyIsALocatedError) {
  const auto dir = scratchDir("bench_bad_family");
  const auto family = writeFile(dir / "bad.yaml", "name: bad\nproblems: [valve_pre_manipulation]\nclutter:\n  - kind: tube\n");
  const RunResult r = runPanelsim("bench-planners --family " + family.string() + " --problems 1 --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("panelsim: " + family.string() + ":4: clutter.0.kind: 'tube' is not one of: box, bar, cage"), std::string::npos)
      << r.output;
  // A family brings its own world.
  const RunResult both = runPanelsim("bench-planners worlds/tank.yaml --family " + family.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(both.status, 2) << both.output;
  EXPECT_NE(both.output.find("excludes"), std::string::npos) << both.output;
}

TEST(BenchPlanners, ASixJointArmIsBenchmarkedWithItsPosturesAndAsksForThemWithout) {
  const std::string worlds = std::string(PANELSIM_SOURCE_DIR) + "/worlds/";
  const auto dir = scratchDir("bench_planners_arm6");
  std::filesystem::remove_all(dir / "out");
  const auto set = writeFile(dir / "one.yaml", "planners:\n  RRTConnect: {}\n");
  RunResult r = runPanelsim("bench-planners " + worlds + "arm6_tasks.yaml --hard-world " + worlds + "arm6_obstacle.yaml --planners " + set.string() +
                            " --runs 1 --time 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = readFile(dir / "out" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5) << csv;
  EXPECT_NE(readFile(dir / "out" / "summary.md").find("arm6_obstacle valve: initial → pre_manipulation"), std::string::npos);
  r = runPanelsim("bench-planners " + worlds + "arm6.yaml --planners " + set.string() + " --runs 1 --out " + (dir / "none").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("arm6.yaml: tasks.valve.initial_posture: missing: "), std::string::npos) << r.output;
}
