#pragma once
// The tables of a planner comparison, from its runs (benchmark.hpp): runs.csv, one row per run,
// and summary.md, one table per problem plus the list of crashed runs.
#include <filesystem>
#include <string>
#include <vector>

#include "planning/benchmark.hpp"

namespace panelsim::planning {

// The q-quantile of the values that are not NaN (linear between order statistics), NaN if none.
double quantile(std::vector<double> v, double q);
// A table cell: `x` by a printf format, "–" for NaN.
std::string cell(double x, const char* format);

void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRecord>& runs);

// Per problem and planner: success % and crashed runs over all runs; time median and p90 over the
// runs that did not crash; medians of length, clearance and simplified length over the solved
// runs. Then every crashed run with its reason.
void writeSummaryMarkdown(const std::filesystem::path& file, const std::vector<RunRecord>& runs, const BenchmarkOptions& options);

}  // namespace panelsim::planning
