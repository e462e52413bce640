#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "study/factor_value.hpp"
#include "study/merge.hpp"
#include "study/plot_script.hpp"
#include "study/ranking_report.hpp"
#include "study/statistics.hpp"
#include "study/study_meta.hpp"
#include "study/trial_row.hpp"

namespace panelsim::study {
namespace {

using nlohmann::json;
using Row = std::vector<std::string>;
using Rows = std::vector<const Row*>;

// The factor every other factor is also broken down by, when the study varies it: the paper's
// claim is the controller on against off.
const std::string kSplitFactor = "controller.visual_kinematic_controller";
constexpr int kBins = 5;  // equal-width bins of a numeric factor

// A factor drawn from a continuous distribution (study.json names each factor's distribution).
bool numericDistribution(const std::string& d) { return d == "uniform" || d == "normal" || d == "truncated_normal"; }

struct Table {
  std::vector<std::string> header;
  std::vector<Row> rows;
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

Table readTable(const std::filesystem::path& csv) {
  const std::vector<std::string> lines = sortedRows(csv);
  Table t;
  t.header = splitCsvLine(lines.front());
  for (std::size_t i = 1; i < lines.size(); ++i) t.rows.push_back(splitCsvLine(lines[i]));
  return t;
}

// What the summary reads of a trial row.
struct Trials {
  const Table& t;
  std::vector<std::string> tasks;  // the tasks the study ran
  int status;

  explicit Trials(const Table& table) : t(table), status(table.column("status")) {
    for (const char* task : {"valve", "hotstab"})
      for (const Row& row : t.rows)
        if (!row[t.column(std::string(task) + "_success")].empty()) {
          tasks.push_back(task);
          break;
        }
  }
  const std::string& at(const Row& row, const std::string& task, const char* column) const { return row[t.column(task + "_" + column)]; }
  // The hot-stab's peak insertion force, "" where not measured (a study written before it was).
  std::string insertionForce(const Row& row) const {
    const int c = t.column("hotstab_insertion_force_n");
    return c < 0 ? "" : row[c];
  }
  // A task counts where it ran, or where the trial died before any task could report.
  bool ran(const Row& row, const std::string& task) const {
    return !at(row, task, "success").empty() || row[status] == "error" || row[status] == "crashed";
  }
  bool ok(const Row& row, const std::string& task) const { return at(row, task, "success") == "1"; }
  bool ok(const Row& row) const { return row[status] == "ok"; }
};

json rate(int k, int n) {
  const Interval w = wilson(k, n);
  return {{"n", n}, {"successes", k}, {"rate", n ? static_cast<double>(k) / n : 0.0}, {"wilson95", {w.low, w.high}}};
}

json distribution(const std::vector<double>& v) {
  if (v.empty()) return {{"n", 0}};
  double sum = 0;
  for (double x : v) sum += x;
  return {{"n", v.size()}, {"mean", sum / v.size()}, {"median", quantile(v, 0.5)}, {"p90", quantile(v, 0.9)},
          {"max", *std::max_element(v.begin(), v.end())}};
}

// Success of the trials and of each task, with the errors of each task, over some rows.
json outcome(const Trials& trials, const Rows& rows) {
  int ok = 0;
  for (const Row* row : rows) ok += trials.ok(*row);
  json out = rate(ok, static_cast<int>(rows.size()));
  for (const std::string& task : trials.tasks) {
    int n = 0, k = 0;
    std::vector<double> ee, target, force;
    for (const Row* row : rows) {
      if (!trials.ran(*row, task)) continue;
      ++n;
      k += trials.ok(*row, task);
      if (const std::string& e = trials.at(*row, task, "ee_error_m"); !e.empty()) ee.push_back(std::stod(e));
      if (const std::string& e = trials.at(*row, task, "target_error_m"); !e.empty()) target.push_back(std::stod(e));
      if (const std::string f = trials.insertionForce(*row); task == "hotstab" && !f.empty()) force.push_back(std::stod(f));
    }
    out["tasks"][task] = rate(k, n);
    out["tasks"][task]["ee_error_m"] = distribution(ee);
    out["tasks"][task]["target_error_m"] = distribution(target);
    if (task == "hotstab") out["tasks"][task]["insertion_force_n"] = distribution(force);
  }
  return out;
}

// How a factor's values fall into the rows of its table: five bins of a numeric factor over the
// range all trials took, or its values, in numeric order when they are numbers, else in the
// order they first appear (the study file's, for a grid).
struct Grouping {
  int column = -1;
  bool binned = false;
  double lo = 0.0, width = 1.0;
  std::vector<std::string> values;

  Grouping(const Table& t, const std::string& key, bool numeric) : column(t.column(key)), binned(numeric) {
    if (binned) {
      double hi = -INFINITY;
      lo = INFINITY;
      for (const Row& row : t.rows) {
        lo = std::min(lo, std::stod(row[column]));
        hi = std::max(hi, std::stod(row[column]));
      }
      width = hi > lo ? (hi - lo) / kBins : 1.0;
      return;
    }
    for (const Row& row : t.rows)
      if (std::find(values.begin(), values.end(), row[column]) == values.end()) values.push_back(row[column]);
    const bool numbers = std::all_of(values.begin(), values.end(), [](const std::string& v) { return numberOf(v).has_value(); });
    if (numbers) std::stable_sort(values.begin(), values.end(), [](const std::string& a, const std::string& b) { return *numberOf(a) < *numberOf(b); });
  }
  int groups() const { return binned ? kBins : static_cast<int>(values.size()); }
  int groupOf(const Row& row) const {
    if (binned) return std::clamp(static_cast<int>((std::stod(row[column]) - lo) / width), 0, kBins - 1);
    return static_cast<int>(std::find(values.begin(), values.end(), row[column]) - values.begin());
  }
  // The level's outcome over `rows`, labelled; empty groups are left out.
  json levels(const Trials& trials, const Rows& rows) const {
    std::vector<Rows> members(static_cast<std::size_t>(groups()));
    for (const Row* row : rows) members[static_cast<std::size_t>(groupOf(*row))].push_back(row);
    json out = json::array();
    for (int g = 0; g < groups(); ++g) {
      if (members[g].empty()) continue;
      json level = outcome(trials, members[g]);
      if (binned) level["bin"] = {lo + g * width, lo + (g + 1) * width};
      else level["level"] = values[g];
      out.push_back(level);
    }
    return out;
  }
};

std::string percent(const json& r) {
  char b[96];
  std::snprintf(b, sizeof b, "%.1f%% (%d/%d) [%.1f, %.1f]", 100.0 * r["rate"].get<double>(), r["successes"].get<int>(), r["n"].get<int>(),
                100.0 * r["wilson95"][0].get<double>(), 100.0 * r["wilson95"][1].get<double>());
  return b;
}

std::string millimetres(const json& d, const char* key) {
  if (!d.contains(key)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 1000.0 * d[key].get<double>());
  return b;
}

std::string newtons(const json& d, const char* key) {
  if (!d.contains(key)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", d[key].get<double>());
  return b;
}

std::string levelLabel(const json& level) {
  if (!level.contains("bin")) return level["level"];
  char b[64];
  std::snprintf(b, sizeof b, "%.4g … %.4g", level["bin"][0].get<double>(), level["bin"][1].get<double>());
  return b;
}

const std::regex& numberPattern() {
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  return number;
}

// The factor ranking per task: success where the task ran, target error where it was measured.
std::vector<Ranking> rankingsOf(const Trials& trials, const std::vector<std::pair<std::string, std::string>>& factors) {
  std::vector<FactorColumn> columns;
  for (const auto& [key, dist] : factors) {
    if (dist == "fixed") continue;
    FactorColumn c{key, numericDistribution(dist), {}};
    for (const Row& row : trials.t.rows) c.values.push_back(row[trials.t.column(key)]);
    columns.push_back(std::move(c));
  }
  std::vector<Ranking> out;
  for (const Response response : {Response::Success, Response::TargetError})
    for (const std::string& task : trials.tasks) {
      std::vector<std::optional<double>> observed;
      for (const Row& row : trials.t.rows) {
        if (response == Response::Success) {
          observed.push_back(trials.ran(row, task) ? std::optional<double>(trials.ok(row, task)) : std::nullopt);
        } else {
          const std::string& e = trials.at(row, task, "target_error_m");
          observed.push_back(e.empty() ? std::nullopt : std::optional<double>(std::stod(e)));
        }
      }
      out.push_back(rankFactors(task, response, columns, observed));
    }
  return out;
}

}  // namespace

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

SummaryFiles writeSummary(const std::filesystem::path& dir) {
  const StudyMeta meta = readMeta(dir / "study.json");
  const Table t = readTable(dir / "trials.csv");
  const Trials trials(t);
  Rows all;
  for (const Row& row : t.rows) all.push_back(&row);

  json s;
  s["study"] = meta.name;
  s["study_hash"] = meta.hash;
  s["trials"] = t.rows.size();
  std::map<std::string, int> statuses;
  for (const Row& row : t.rows) statuses[row[trials.status]]++;
  s["status"] = statuses;
  const json whole = outcome(trials, all);
  s["overall"] = rate(whole["successes"], whole["n"]);
  s["tasks"] = whole.contains("tasks") ? whole["tasks"] : json::object();

  // Per factor: levels or bins; and, when the study switches the controller, the same per
  // controller setting.
  std::optional<Grouping> split;
  for (const auto& [key, dist] : meta.factors)
    if (key == kSplitFactor && !numericDistribution(dist)) split.emplace(t, key, false);
  for (const auto& [key, dist] : meta.factors) {
    const Grouping grouping(t, key, numericDistribution(dist));
    s["factors"][key] = {{"distribution", dist}, {"levels", grouping.levels(trials, all)}};
    if (!split || key == kSplitFactor) continue;
    json by = json::array();
    for (std::size_t v = 0; v < split->values.size(); ++v) {
      Rows members;
      for (const Row* row : all)
        if (split->groupOf(*row) == static_cast<int>(v)) members.push_back(row);
      by.push_back({{"value", split->values[v]}, {"levels", grouping.levels(trials, members)}});
    }
    s["factors"][key]["by"] = {{"factor", kSplitFactor}, {"groups", by}};
  }

  // Failures ranked: by task, phase and reason (errors and crashes by their message), reasons
  // that differ only in their numbers counted as one.
  // Each class keeps its trials' indices, in the file's (index) order: its first is the example
  // whose replay the summary names.
  struct Failures {
    std::vector<std::string> reasons;
    std::vector<std::uint64_t> trials;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Failures> failures;
  const int indexColumn = t.column("index");
  for (const Row& row : t.rows) {
    const std::string& st = row[trials.status];
    const std::uint64_t index = std::stoull(row[indexColumn]);
    if (st == "error" || st == "crashed") {
      const std::string& e = row[t.column("error")];
      Failures& f = failures[{"-", st, reasonPattern(e)}];
      f.reasons.push_back(e);
      f.trials.push_back(index);
      continue;
    }
    for (const std::string& task : trials.tasks)
      if (trials.at(row, task, "success") == "0") {
        const std::string& why = trials.at(row, task, "reason");
        Failures& f = failures[{task, trials.at(row, task, "failed_phase"), reasonPattern(why)}];
        f.reasons.push_back(why);
        f.trials.push_back(index);
      }
  }
  std::vector<std::pair<std::tuple<std::string, std::string, std::string>, Failures>> ranked(failures.begin(), failures.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second.trials.size() > b.second.trials.size(); });
  s["failures"] = json::array();
  for (const auto& [what, f] : ranked) {
    s["failures"].push_back({{"task", std::get<0>(what)}, {"phase", std::get<1>(what)}, {"reason", joinReasons(f.reasons)},
                             {"count", f.trials.size()}, {"trials", f.trials}, {"replay", replayCommand(dir, f.trials.front())}});
  }

  const std::vector<Ranking> rankings = rankingsOf(trials, meta.factors);
  s["ranking"] = rankingJson(rankings);

  SummaryFiles files{dir / "summary.json", dir / "summary.md", static_cast<int>(t.rows.size())};
  std::ofstream(files.json) << s.dump(2) << "\n";

  std::ostringstream md;
  md << "# Study " << meta.name << "\n\n" << t.rows.size() << " trials";
  for (const auto& [st, n] : statuses) md << ", " << n << " " << st;
  md << ". Success rates with Wilson 95% intervals; errors in mm: ee = end-effector true minus believed (the largest at the "
        "task's waypoints), target = end-effector true minus true target at the manipulation waypoint.\n\n";
  md << "| task | success | ee error median | ee error p90 | target error median |\n|---|---|---|---|---|\n";
  md << "| all (trial) | " << percent(s["overall"]) << " | | | |\n";
  for (const std::string& task : trials.tasks) {
    const json& r = s["tasks"][task];
    md << "| " << task << " | " << percent(r) << " | " << millimetres(r["ee_error_m"], "median") << " | " << millimetres(r["ee_error_m"], "p90")
       << " | " << millimetres(r["target_error_m"], "median") << " |\n";
  }
  // The hot-stab's insertion forces, where the rows have them (studies written before they were do not).
  const json insertionForce = s["tasks"].value("hotstab", json::object()).value("insertion_force_n", json::object());
  const bool forces = insertionForce.value("n", 0) > 0;
  if (forces) {
    md << "\nHot-stab insertion force, the socket's largest push back along its axis in each trial (N): median " << newtons(insertionForce, "median")
       << ", p90 " << newtons(insertionForce, "p90") << ", max " << newtons(insertionForce, "max") << ".\n";
  }
  std::string fixed;
  for (const auto& [key, dist] : meta.factors)
    if (dist == "fixed" && !s["factors"][key]["levels"].empty())
      fixed += (fixed.empty() ? "" : ", ") + key + " = " + s["factors"][key]["levels"][0]["level"].get<std::string>();
  if (!fixed.empty()) md << "\nFixed for every trial: " << fixed << ".\n";
  md << rankingMarkdown(rankings);
  for (const auto& [key, dist] : meta.factors) {
    if (dist == "fixed") continue;  // one level: the overall rates
    const json& factor = s["factors"][key];
    md << "\n## " << key << " (" << dist << ")\n\n| value | trials | success |";
    for (const std::string& task : trials.tasks) {
      md << " " << task << " | " << task << " ee error median | " << task << " target error median |";
      if (task == "hotstab" && forces) md << " hotstab insertion force median (N) |";
    }
    md << "\n|---|---|---|";
    for (const std::string& task : trials.tasks) md << (task == "hotstab" && forces ? "---|---|---|---|" : "---|---|---|");
    md << "\n";
    for (const json& level : factor["levels"]) {
      md << "| " << levelLabel(level) << " | " << level["n"].get<int>() << " | " << percent(level) << " |";
      for (const std::string& task : trials.tasks) {
        const json& r = level["tasks"][task];
        md << " " << percent(r) << " | " << millimetres(r["ee_error_m"], "median") << " | " << millimetres(r["target_error_m"], "median") << " |";
        if (task == "hotstab" && forces) md << " " << newtons(r["insertion_force_n"], "median") << " |";
      }
      md << "\n";
    }
    if (!factor.contains("by")) continue;
    // One row per level, the controller's settings side by side.
    md << "\n### " << key << ", by " << kSplitFactor << "\n\n| value |";
    for (const json& g : factor["by"]["groups"])
      md << " " << g["value"].get<std::string>() << ": success | ee error median | target error median |";
    md << "\n|---|";
    for (std::size_t k = 0; k < factor["by"]["groups"].size(); ++k) md << "---|---|---|";
    md << "\n";
    for (const json& level : factor["levels"]) {
      const std::string label = levelLabel(level);
      md << "| " << label << " |";
      for (const json& g : factor["by"]["groups"]) {
        const auto it = std::find_if(g["levels"].begin(), g["levels"].end(), [&](const json& l) { return levelLabel(l) == label; });
        if (it == g["levels"].end()) {
          md << " - | - | - |";
          continue;
        }
        // The first task's errors (the trial's success covers both).
        const json errors = trials.tasks.empty() ? json::object() : (*it)["tasks"][trials.tasks.front()];
        md << " " << percent(*it) << " | " << (errors.empty() ? "-" : millimetres(errors["ee_error_m"], "median")) << " | "
           << (errors.empty() ? "-" : millimetres(errors["target_error_m"], "median")) << " |";
      }
      md << "\n";
    }
  }
  md << "\n## Failures, most frequent first\n\n";
  if (s["failures"].empty()) md << "None.\n";
  else md << "The replay command of each runs its first example again (a crashed trial's may crash again) and writes its 3D replay.\n\n"
             "| count | task | phase | reason | replay the first |\n|---|---|---|---|---|\n";
  for (const json& f : s["failures"])
    md << "| " << f["count"].get<int>() << " | " << f["task"].get<std::string>() << " | " << f["phase"].get<std::string>() << " | "
       << f["reason"].get<std::string>() << " | `" << f["replay"].get<std::string>() << "` |\n";
  std::ofstream(files.markdown) << md.str();
  return files;
}

std::string replayCommand(const std::filesystem::path& dir, std::uint64_t index) {
  const std::string n = std::to_string(index);
  return "build/panelsim run --from " + dir.string() + " --trial " + n + " --out " + (dir / "replays" / ("trial-" + n)).string();
}

bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir) { return runPlotScript("plot_study.py", dir, dataDir); }

}  // namespace panelsim::study
