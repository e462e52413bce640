#include "planning/benchmark_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "core/csv.hpp"

namespace panelsim::planning {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool crashed(const RunRecord& r) { return !r.crash.empty(); }

// Distinct values of a field, in the order they first appear.
template <class Key>
std::vector<std::string> firstSeen(const std::vector<RunRecord>& runs, Key key) {
  std::vector<std::string> out;
  for (const auto& r : runs) {
    const std::string* value = key(r);
    if (value && std::find(out.begin(), out.end(), *value) == out.end()) out.push_back(*value);
  }
  return out;
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string cell(double x, const char* format) {
  if (std::isnan(x)) return "–";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRecord>& runs) {
  std::ofstream out(file);
  out << "problem,planner,run,solved,status,time_s,length_rad,clearance_m,simplified_length_rad,simplified_clearance_m,simplify_time_s,"
         "crash\n";
  const auto value = [](double x) { return std::isnan(x) ? std::string() : cell(x, "%.9g"); };
  for (const auto& r : runs) {
    out << core::csvField(r.problem) << "," << core::csvField(r.planner) << "," << r.run << "," << (r.solved ? 1 : 0) << "," << r.status
        << "," << value(r.time) << "," << value(r.length) << "," << value(r.clearance) << "," << value(r.simplifiedLength) << ","
        << value(r.simplifiedClearance) << "," << value(r.simplifyTime) << "," << core::csvField(r.crash) << "\n";
  }
}

void writeSummaryMarkdown(const std::filesystem::path& file, const std::vector<RunRecord>& runs, const BenchmarkOptions& options) {
  std::ofstream out(file);
  out << "# Planner comparison\n\n" << options.runs << " runs per planner and problem, at most " << options.timeLimit
      << " s each (seed " << options.seed << "). Success and crashed runs over all runs; time over the runs that did not crash; "
      << "length (joint space, rad), clearance (m, at the path's vertices) and simplified length are medians over the solved runs.\n";
  const auto problems = firstSeen(runs, [](const RunRecord& r) { return &r.problem; });
  for (const auto& problem : problems) {
    out << "\n## " << problem << "\n\n";
    out << "| planner | success % | crashed | time median (ms) | time p90 (ms) | length (rad) | clearance (m) | simplified length (rad) |\n";
    out << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    const auto planners = firstSeen(runs, [&](const RunRecord& r) { return r.problem == problem ? &r.planner : nullptr; });
    for (const auto& planner : planners) {
      std::vector<double> time, length, clearance, simplified;
      int solved = 0, total = 0, crashes = 0;
      for (const auto& r : runs) {
        if (r.problem != problem || r.planner != planner) continue;
        ++total;
        solved += r.solved ? 1 : 0;
        crashes += crashed(r) ? 1 : 0;
        if (!crashed(r)) time.push_back(r.time * 1e3);
        length.push_back(r.length);
        clearance.push_back(r.clearance);
        simplified.push_back(r.simplifiedLength);
      }
      out << "| " << planner << " | " << cell(100.0 * solved / std::max(total, 1), "%.0f") << " | " << crashes << " | "
          << cell(quantile(time, 0.5), "%.2f") << " | " << cell(quantile(time, 0.9), "%.2f") << " | " << cell(quantile(length, 0.5), "%.3f")
          << " | " << cell(quantile(clearance, 0.5), "%.4f") << " | " << cell(quantile(simplified, 0.5), "%.3f") << " |\n";
    }
  }
  const auto crashedCount = std::count_if(runs.begin(), runs.end(), crashed);
  out << "\n## Crashed runs\n\n";
  if (crashedCount == 0) out << "None of the " << runs.size() << " runs crashed.\n";
  else out << crashedCount << " of " << runs.size() << " runs crashed (status CRASH in the OMPL logs):\n\n";
  for (const auto& r : runs) {
    if (crashed(r)) out << "- " << r.problem << ", " << r.planner << " run " << r.run + 1 << "/" << options.runs << ": " << r.crash << " after " << cell(r.time, "%.3g") << " s\n";
  }
}

}  // namespace panelsim::planning
