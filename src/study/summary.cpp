#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <tuple>

#include "core/error.hpp"
#include "study/factor_value.hpp"
#include "study/plot_script.hpp"
#include "study/summary_json.hpp"
#include "study/summary_markdown.hpp"

namespace panelsim::study {
namespace {

using Rows = std::vector<const TrialRow*>;

constexpr int kBins = 5;  // equal-width bins of a numeric factor

// A factor drawn from a continuous distribution (study.json names each factor's distribution).
bool numericDistribution(const std::string& d) { return d == "uniform" || d == "normal" || d == "truncated_normal"; }

// The column of a factor in the rows' factors.
std::size_t factorColumn(const TrialTable& table, const std::string& key) {
  const auto& keys = table.layout.factorKeys;
  const auto it = std::find(keys.begin(), keys.end(), key);
  if (it == keys.end()) throw core::InputError("trials.csv: no column for the factor '" + key + "' that study.json names");
  return static_cast<std::size_t>(it - keys.begin());
}

double numericValue(const TrialRow& row, std::size_t column, const std::string& key) {
  const std::optional<double> v = numberOf(row.factors[column]);
  if (!v) throw core::InputError("trials.csv: trial " + std::to_string(row.index) + ": " + key + ": '" + row.factors[column] + "' is not a number");
  return *v;
}

// Success of the trials and of each task, with the errors of each task, over some rows.
Outcome outcomeOf(const std::vector<std::string>& tasks, const Rows& rows) {
  int ok = 0;
  for (const TrialRow* row : rows) ok += row->status == TrialStatus::Ok;
  Outcome out{rateOf(ok, static_cast<int>(rows.size())), {}};
  for (const std::string& task : tasks) {
    int n = 0, k = 0;
    std::vector<double> ee, target, force;
    for (const TrialRow* row : rows) {
      if (!row->ran(task)) continue;
      ++n;
      k += row->succeeded(task);
      const TaskColumns& c = row->task(task);
      if (c.believedError) ee.push_back(*c.believedError);
      if (c.targetError) target.push_back(*c.targetError);
      if (task == "hotstab" && row->insertionForce) force.push_back(*row->insertionForce);
    }
    TaskSummary t{task, rateOf(k, n), spreadOf(ee), spreadOf(target), std::nullopt};
    if (task == "hotstab") t.insertionForce = spreadOf(force);
    out.tasks.push_back(std::move(t));
  }
  return out;
}

// How a factor's values fall into the rows of its table: five bins of a numeric factor over the
// range all trials took, or its values, in numeric order when they are numbers, else in the
// order they first appear (the study file's, for a grid).
class Grouping {
 public:
  Grouping(const TrialTable& table, const std::string& key, bool numeric) : key_(key), column_(factorColumn(table, key)), binned_(numeric) {
    if (binned_) {
      double hi = -INFINITY;
      lo_ = INFINITY;
      for (const TrialRow& row : table.rows) {
        lo_ = std::min(lo_, numericValue(row, column_, key_));
        hi = std::max(hi, numericValue(row, column_, key_));
      }
      width_ = hi > lo_ ? (hi - lo_) / kBins : 1.0;
      return;
    }
    for (const TrialRow& row : table.rows)
      if (std::find(values_.begin(), values_.end(), row.factors[column_]) == values_.end()) values_.push_back(row.factors[column_]);
    const bool numbers = std::all_of(values_.begin(), values_.end(), [](const std::string& v) { return numberOf(v).has_value(); });
    if (numbers) std::stable_sort(values_.begin(), values_.end(), [](const std::string& a, const std::string& b) { return *numberOf(a) < *numberOf(b); });
  }
  const std::vector<std::string>& values() const { return values_; }
  int groups() const { return binned_ ? kBins : static_cast<int>(values_.size()); }
  int groupOf(const TrialRow& row) const {
    if (binned_) return std::clamp(static_cast<int>((numericValue(row, column_, key_) - lo_) / width_), 0, kBins - 1);
    return static_cast<int>(std::find(values_.begin(), values_.end(), row.factors[column_]) - values_.begin());
  }
  // Each group's outcome over `rows`; empty groups are left out.
  std::vector<Level> levels(const std::vector<std::string>& tasks, const Rows& rows) const {
    std::vector<Rows> members(static_cast<std::size_t>(groups()));
    for (const TrialRow* row : rows) members[static_cast<std::size_t>(groupOf(*row))].push_back(row);
    std::vector<Level> out;
    for (int g = 0; g < groups(); ++g) {
      if (members[g].empty()) continue;
      Level level;
      level.outcome = outcomeOf(tasks, members[g]);
      if (binned_) level.bin = std::make_pair(lo_ + g * width_, lo_ + (g + 1) * width_);
      else level.value = values_[g];
      out.push_back(std::move(level));
    }
    return out;
  }

 private:
  std::string key_;
  std::size_t column_;
  bool binned_;
  double lo_ = 0.0, width_ = 1.0;
  std::vector<std::string> values_;
};

// Failures ranked: by task, phase and reason (errors and crashes by their message), reasons that
// differ only in their numbers counted as one; ties keep the order of their keys.
std::vector<FailureClass> failuresOf(const std::vector<std::string>& tasks, const TrialTable& table, const std::filesystem::path& dir) {
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<std::vector<std::string>, std::vector<std::uint64_t>>> classes;
  const auto add = [&](const std::string& task, const std::string& phase, const std::string& reason, std::uint64_t index) {
    auto& [reasons, trials] = classes[{task, phase, reasonPattern(reason)}];
    reasons.push_back(reason);
    trials.push_back(index);
  };
  for (const TrialRow& row : table.rows) {
    if (row.status == TrialStatus::Error || row.status == TrialStatus::Crashed) {
      add("-", statusName(row.status), row.error, row.index);
      continue;
    }
    for (const std::string& task : tasks)
      if (row.task(task).success == false) add(task, row.task(task).failedPhase, row.task(task).reason, row.index);
  }
  std::vector<FailureClass> out;
  for (const auto& [what, members] : classes) {
    const auto& [reasons, trials] = members;
    out.push_back({std::get<0>(what), std::get<1>(what), joinReasons(reasons), trials, replayCommand(dir, trials.front())});
  }
  std::stable_sort(out.begin(), out.end(), [](const FailureClass& a, const FailureClass& b) { return a.trials.size() > b.trials.size(); });
  return out;
}

// The factor ranking per task: success where the task ran, target error where it was measured.
std::vector<Ranking> rankingsOf(const std::vector<std::string>& tasks, const TrialTable& table, const StudyMeta& meta) {
  std::vector<FactorColumn> columns;
  for (const auto& [key, dist] : meta.factors) {
    if (dist == "fixed") continue;
    FactorColumn c{key, numericDistribution(dist), {}};
    const std::size_t column = factorColumn(table, key);
    for (const TrialRow& row : table.rows) c.values.push_back(row.factors[column]);
    columns.push_back(std::move(c));
  }
  std::vector<Ranking> out;
  for (const Response response : {Response::Success, Response::TargetError})
    for (const std::string& task : tasks) {
      std::vector<std::optional<double>> observed;
      for (const TrialRow& row : table.rows) {
        if (response == Response::Success) observed.push_back(row.ran(task) ? std::optional<double>(row.succeeded(task)) : std::nullopt);
        else observed.push_back(row.task(task).targetError);
      }
      out.push_back(rankFactors(task, response, columns, observed));
    }
  return out;
}

const std::regex& numberPattern() {
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  return number;
}

}  // namespace

Rate rateOf(int successes, int n) { return {n, successes, n ? static_cast<double>(successes) / n : 0.0, wilson(successes, n)}; }

Spread spreadOf(const std::vector<double>& v) {
  if (v.empty()) return {};
  double sum = 0;
  for (double x : v) sum += x;
  return {static_cast<int>(v.size()), sum / v.size(), quantile(v, 0.5), quantile(v, 0.9), *std::max_element(v.begin(), v.end())};
}

std::string Level::label() const {
  if (!bin) return value;
  char b[64];
  std::snprintf(b, sizeof b, "%.4g … %.4g", bin->first, bin->second);
  return b;
}

bool StudySummary::hasInsertionForces() const {
  for (const TaskSummary& t : overall.tasks)
    if (t.insertionForce && t.insertionForce->n > 0) return true;
  return false;
}

StudySummary summarize(const StudyMeta& meta, const TrialTable& table, const std::filesystem::path& dir) {
  StudySummary s;
  s.name = meta.name;
  s.hash = meta.hash;
  s.trials = static_cast<int>(table.rows.size());
  for (const char* task : {"valve", "hotstab"})
    if (std::any_of(table.rows.begin(), table.rows.end(), [&](const TrialRow& row) { return row.task(task).success.has_value(); }))
      s.tasks.push_back(task);
  Rows all;
  for (const TrialRow& row : table.rows) {
    all.push_back(&row);
    s.statuses[statusName(row.status)]++;
  }
  s.overall = outcomeOf(s.tasks, all);

  // Per factor: levels or bins; and, when the study switches the controller, the same per
  // controller setting.
  std::optional<Grouping> split;
  for (const auto& [key, dist] : meta.factors)
    if (key == kSplitFactor && !numericDistribution(dist)) split.emplace(table, key, false);
  for (const auto& [key, dist] : meta.factors) {
    const Grouping grouping(table, key, numericDistribution(dist));
    FactorSummary f{key, dist, grouping.levels(s.tasks, all), std::nullopt};
    if (split && key != kSplitFactor) {
      f.byController.emplace();
      for (std::size_t v = 0; v < split->values().size(); ++v) {
        Rows members;
        for (const TrialRow* row : all)
          if (split->groupOf(*row) == static_cast<int>(v)) members.push_back(row);
        f.byController->push_back({split->values()[v], grouping.levels(s.tasks, members)});
      }
    }
    s.factors.push_back(std::move(f));
  }
  s.failures = failuresOf(s.tasks, table, dir);
  s.rankings = rankingsOf(s.tasks, table, meta);
  return s;
}

std::string reasonPattern(const std::string& reason) { return std::regex_replace(reason, numberPattern(), "#"); }

std::string joinReasons(const std::vector<std::string>& reasons) {
  if (reasons.empty()) return "";
  // Each number's place: the smallest and largest value written there.
  std::vector<std::pair<std::string, std::string>> range;  // as written
  for (const std::string& reason : reasons) {
    std::size_t slot = 0;
    for (auto it = std::sregex_iterator(reason.begin(), reason.end(), numberPattern()); it != std::sregex_iterator(); ++it, ++slot) {
      const std::string v = it->str();
      if (slot == range.size()) range.emplace_back(v, v);
      if (std::stod(v) < std::stod(range[slot].first)) range[slot].first = v;
      if (std::stod(v) > std::stod(range[slot].second)) range[slot].second = v;
    }
  }
  const std::string& first = reasons.front();
  std::string out;
  std::size_t slot = 0, last = 0;
  for (auto it = std::sregex_iterator(first.begin(), first.end(), numberPattern()); it != std::sregex_iterator(); ++it, ++slot) {
    out += first.substr(last, static_cast<std::size_t>(it->position()) - last);
    out += range[slot].first == range[slot].second ? range[slot].first : range[slot].first + "–" + range[slot].second;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + first.substr(last);
}

std::string replayCommand(const std::filesystem::path& dir, std::uint64_t index) {
  const std::string n = std::to_string(index);
  return "build/panelsim run --from " + dir.string() + " --trial " + n + " --out " + (dir / "replays" / ("trial-" + n)).string();
}

SummaryFiles writeSummary(const std::filesystem::path& dir) {
  const StudySummary s = summarize(readMeta(dir / "study.json"), readTrials(dir / "trials.csv"), dir);
  SummaryFiles files{dir / "summary.json", dir / "summary.md", s.trials};
  std::ofstream(files.json) << summaryJson(s).dump(2) << "\n";
  std::ofstream(files.markdown) << summaryMarkdown(s);
  return files;
}

bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir) { return runPlotScript("plot_study.py", dir, dataDir); }

}  // namespace panelsim::study
