#include "planning/family_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "core/csv.hpp"
#include "planning/benchmark_tables.hpp"

namespace panelsim::planning {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const FamilyProblem* problemOf(const FamilySample& sample, const std::string& name) {
  for (const auto& p : sample.problems)
    if (p.bench.problem.name == name) return &p;
  return nullptr;
}

// The planners in the order of the runs.
std::vector<std::string> plannersOf(const std::vector<RunRecord>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs)
    if (std::find(out.begin(), out.end(), r.planner) == out.end()) out.push_back(r.planner);
  return out;
}

// One table over the problems `keep` accepts.
template <class Keep>
void table(std::ostream& out, const std::string& title, const FamilySample& sample, const std::vector<RunRecord>& runs, Keep keep) {
  int problems = 0;
  for (const auto& p : sample.problems) problems += keep(p) ? 1 : 0;
  out << "\n## " << title << " (" << problems << " problem" << (problems == 1 ? "" : "s") << ")\n\n";
  if (problems == 0) return;
  out << "| planner | success % | crashed | time median (ms) | time p90 (ms) | simplified / straight length |\n";
  out << "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& planner : plannersOf(runs)) {
    std::vector<double> time, ratio;
    int solved = 0, total = 0, crashes = 0;
    for (const auto& r : runs) {
      const FamilyProblem* p = problemOf(sample, r.problem);
      if (r.planner != planner || !p || !keep(*p)) continue;
      ++total;
      solved += r.solved ? 1 : 0;
      crashes += r.crash.empty() ? 0 : 1;
      if (r.crash.empty()) time.push_back(r.time * 1e3);
      ratio.push_back(r.solved && p->difficulty.straightLength > 0.0 ? r.simplifiedLength / p->difficulty.straightLength : kNaN);
    }
    out << "| " << planner << " | " << cell(100.0 * solved / std::max(total, 1), "%.0f") << " | " << crashes << " | "
        << cell(quantile(time, 0.5), "%.1f") << " | " << cell(quantile(time, 0.9), "%.1f") << " | " << cell(quantile(ratio, 0.5), "%.2f")
        << " |\n";
  }
}

}  // namespace

void writeProblemsCsv(const std::filesystem::path& file, const FamilySample& sample) {
  std::set<std::string> names;
  for (const auto& p : sample.problems)
    for (const auto& [name, value] : p.parameters) names.insert(name);
  std::ofstream out(file);
  out << "slug,name,draw,approach,blocks,straight_length_rad,straight_clearance_m,straight_blocked,opening_m";
  for (const auto& n : names) out << "," << core::csvField(n);
  out << "\n";
  for (const auto& p : sample.problems) {
    const Difficulty& d = p.difficulty;
    out << p.bench.slug << "," << core::csvField(p.bench.problem.name) << "," << p.draw << "," << p.approach << "," << p.blocks << ","
        << cell(d.straightLength, "%.6g") << "," << cell(d.straightClearance, "%.6g") << "," << cell(d.straightBlocked, "%.4g") << ","
        << (d.opening ? cell(*d.opening, "%.6g") : "");
    for (const auto& n : names) {
      const auto it = std::find_if(p.parameters.begin(), p.parameters.end(), [&](const auto& kv) { return kv.first == n; });
      out << "," << (it == p.parameters.end() ? "" : cell(it->second, "%.6g"));
    }
    out << "\n";
  }
}

void writeFamilySummary(const std::filesystem::path& file, const FamilySpec& family, const FamilySample& sample,
                        const std::vector<RunRecord>& runs, const BenchmarkOptions& options) {
  std::ofstream out(file);
  out << "# Planner comparison over the family " << family.name << "\n\n"
      << sample.problems.size() << " problems sampled from " << family.source.filename().string() << " (seed " << options.seed << ", "
      << sample.draws << " draws, " << sample.rejected.size() << " rejected as not posable), " << options.runs
      << " run(s) per planner and problem, at most " << options.timeLimit << " s each. Success and crashed runs over all runs; time over "
      << "the runs that did not crash; path quality is the median, over the solved runs, of the simplified path's joint-space length "
      << "divided by the straight segment's from the start to the nearest goal (1 is the straight line). Each problem's difficulty "
      << "(problems.csv): the straight segment's clearance (0 when it touches) and the fraction of it in collision.\n";
  std::vector<double> clearance, blockedShare;
  for (const auto& p : sample.problems) {
    clearance.push_back(p.difficulty.straightClearance);
    blockedShare.push_back(p.difficulty.straightBlocked);
  }
  out << "\nStraight path: clearance median " << cell(quantile(clearance, 0.5), "%.3f") << " m (min " << cell(quantile(clearance, 0.0), "%.3f")
      << ", max " << cell(quantile(clearance, 1.0), "%.3f") << "); fraction in collision median " << cell(quantile(blockedShare, 0.5), "%.2f")
      << " (max " << cell(quantile(blockedShare, 1.0), "%.2f") << ").\n";
  if (!sample.rejected.empty()) {
    std::map<std::string, int> reasons;
    for (const auto& [draw, why] : sample.rejected) ++reasons[why];
    out << "\nRejected draws:\n\n";
    for (const auto& [why, n] : reasons) out << "- " << n << " × " << why << "\n";
  }
  table(out, "All problems", sample, runs, [](const FamilyProblem&) { return true; });
  table(out, "Straight path free", sample, runs, [](const FamilyProblem& p) { return p.difficulty.straightBlocked == 0.0; });
  table(out, "Straight path blocked", sample, runs, [](const FamilyProblem& p) { return p.difficulty.straightBlocked > 0.0; });
  std::vector<double> openings;
  for (const auto& p : sample.problems)
    if (p.difficulty.opening) openings.push_back(*p.difficulty.opening);
  if (!openings.empty()) {
    const double lo = *std::min_element(openings.begin(), openings.end()), hi = *std::max_element(openings.begin(), openings.end());
    const double step = (hi - lo) / 3.0;
    for (int b = 0; b < 3; ++b) {
      const double a = lo + b * step, z = b == 2 ? hi : lo + (b + 1) * step;
      const std::string title = "Opening " + cell(a * 100.0, "%.1f") + "–" + cell(z * 100.0, "%.1f") + " cm";
      table(out, title, sample, runs, [&](const FamilyProblem& p) {
        const double w = p.difficulty.opening.value_or(kNaN);
        return w >= a && (b == 2 ? w <= z : w < z);
      });
    }
  }
  const auto crashed = std::count_if(runs.begin(), runs.end(), [](const RunRecord& r) { return !r.crash.empty(); });
  out << "\n## Crashed runs\n\n";
  if (crashed == 0) out << "None of the " << runs.size() << " runs crashed.\n";
  for (const auto& r : runs)
    if (!r.crash.empty()) out << "- " << r.problem << ", " << r.planner << " run " << r.run + 1 << ": " << r.crash << "\n";
}

}  // namespace panelsim::planning
