#pragma once
// The tables of a planner comparison over a family of problems (`bench-planners --family`):
// problems.csv, one row per sampled problem with what was sampled and its difficulty, and
// summary.md, each planner's success, time and path quality over all problems and by difficulty.
// runs.csv (benchmark_tables.hpp) holds the runs themselves; its `problem` column is the
// problems' `name`.
#include <filesystem>
#include <vector>

#include "planning/benchmark.hpp"
#include "planning/problem_family.hpp"

namespace panelsim::planning {

void writeProblemsCsv(const std::filesystem::path& file, const FamilySample& sample);

// Per planner: success %, crashed runs, time median and p90 (runs that did not crash), and the
// median of simplified length over the straight path's length (solved runs): over all problems,
// then with the straight path free and blocked, then (for a family with a cage) by opening width
// in three equal bins of the sampled range.
void writeFamilySummary(const std::filesystem::path& file, const FamilySpec& family, const FamilySample& sample,
                        const std::vector<RunRecord>& runs, const BenchmarkOptions& options);

}  // namespace panelsim::planning
