#include "planning/benchmark_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/support.hpp"

using namespace panelsim;

namespace {

std::vector<planning::RunRecord> someRuns() {
  const double nan = std::nan("");
  planning::RunRecord solved{"valve: initial → pre_manipulation", "RRT", 0, true, "solved", "", 0.002, 1.5, 0.01, 1.2, 0.02, 0.001};
  planning::RunRecord timeout{"valve: initial → pre_manipulation", "RRT", 1, false, "timeout", "", 0.5, nan, nan, nan, nan, nan};
  planning::RunRecord crashed{"valve: initial → pre_manipulation", "kBITstar", 0, false, "crashed", "killed by signal 11 (Segmentation fault)",
                              0.125, nan, nan, nan, nan, nan};
  return {solved, timeout, crashed};
}

}  // namespace

TEST(BenchmarkTables, RunsCsvHasTheStatusAndTheCrash) {
  const auto file = test::scratchDir("tables") / "runs.csv";
  planning::writeRunsCsv(file, someRuns());
  EXPECT_EQ(test::readText(file),
            "problem,planner,run,solved,status,time_s,length_rad,clearance_m,simplified_length_rad,simplified_clearance_m,simplify_time_s,crash\n"
            "valve: initial → pre_manipulation,RRT,0,1,solved,0.002,1.5,0.01,1.2,0.02,0.001,\n"
            "valve: initial → pre_manipulation,RRT,1,0,timeout,0.5,,,,,,\n"
            "valve: initial → pre_manipulation,kBITstar,0,0,crashed,0.125,,,,,,killed by signal 11 (Segmentation fault)\n");
}

TEST(BenchmarkTables, SummaryCountsAndListsTheCrashedRuns) {
  const auto file = test::scratchDir("tables") / "summary.md";
  planning::BenchmarkOptions options;
  options.runs = 2;
  planning::writeSummaryMarkdown(file, someRuns(), options);
  const std::string md = test::readText(file);
  for (const char* text : {"| planner | success % | crashed | time median (ms) | time p90 (ms) | length (rad) | clearance (m) | simplified length (rad) |",
                           "| RRT | 50 | 0 | 251.00 | 450.20 | 1.500 | 0.0100 | 1.200 |", "| kBITstar | 0 | 1 | – | – | – | – | – |",
                           "1 of 3 runs crashed (status CRASH in the OMPL logs):",
                           "- valve: initial → pre_manipulation, kBITstar run 1/2: killed by signal 11 (Segmentation fault) after 0.125 s"}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  planning::writeSummaryMarkdown(file, {someRuns()[0]}, options);
  EXPECT_NE(test::readText(file).find("None of the 1 runs crashed."), std::string::npos);
}
