#include "planning/family_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/support.hpp"

using namespace panelsim;

namespace {

planning::FamilyProblem problem(int index, double opening, double blocked) {
  planning::FamilyProblem p;
  p.bench.slug = "cage_00" + std::to_string(index);
  p.bench.problem.name = p.bench.slug + ":valve_pre_manipulation";
  p.draw = index;
  p.approach = "valve_pre_manipulation";
  p.blocks = 8;
  p.parameters = {{"cage.opening", opening}};
  p.difficulty = {0.5, blocked > 0.0 ? 0.0 : 0.01, blocked, opening};
  return p;
}

planning::RunRecord run(const std::string& problem, const std::string& planner, bool solved, double time, double simplified) {
  planning::RunRecord r;
  r.problem = problem;
  r.planner = planner;
  r.solved = solved;
  r.status = solved ? "solved" : "timeout";
  r.time = time;
  r.simplifiedLength = solved ? simplified : std::nan("");
  return r;
}

}  // namespace

TEST(FamilyTables, TheSummaryReportsEachPlannerByDifficulty) {
  planning::FamilySample sample;
  sample.problems = {problem(0, 0.10, 0.5), problem(1, 0.13, 0.0), problem(2, 0.16, 0.2)};
  sample.draws = 4;
  sample.rejected = {{3, "the start collides"}};
  std::vector<planning::RunRecord> runs;
  for (const auto& p : sample.problems) {
    const bool narrow = p.difficulty.opening < 0.11;
    runs.push_back(run(p.bench.problem.name, "A", !narrow, narrow ? 1.0 : 0.1, 1.0));
    runs.push_back(run(p.bench.problem.name, "B", true, 0.2, 1.5));
  }
  planning::FamilySpec family;
  family.name = "cage";
  family.source = "planners/families/cage.yaml";
  planning::BenchmarkOptions options;
  options.runs = 1;
  const auto dir = test::scratchDir("family_tables");
  planning::writeFamilySummary(dir / "summary.md", family, sample, runs, options);
  const std::string md = test::readText(dir / "summary.md");
  for (const char* text : {"3 problems sampled from cage.yaml (seed 1, 4 draws, 1 rejected as not posable)", "- 1 × the start collides",
                           "## All problems (3 problems)", "| A | 67 | 0 | 100.0 | 820.0 | 2.00 |", "| B | 100 | 0 | 200.0 | 200.0 | 3.00 |",
                           "## Straight path free (1 problem)", "## Straight path blocked (2 problems)", "## Opening 10.0–12.0 cm (1 problem)",
                           "| A | 0 | 0 | 1000.0 | 1000.0 | – |", "## Opening 14.0–16.0 cm (1 problem)", "None of the 6 runs crashed."}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  planning::writeProblemsCsv(dir / "problems.csv", sample);
  const std::string csv = test::readText(dir / "problems.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "slug,name,draw,approach,blocks,straight_length_rad,straight_clearance_m,straight_blocked,opening_m,cage.opening");
  EXPECT_NE(csv.find("cage_000,cage_000:valve_pre_manipulation,0,valve_pre_manipulation,8,0.5,0,0.5,0.1,0.1\n"), std::string::npos) << csv;
}
