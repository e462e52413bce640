#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "study/merge.hpp"
#include "study/statistics.hpp"
#include "study/study_meta.hpp"
#include "study/trial_row.hpp"

namespace panelsim::study {
namespace {

using nlohmann::json;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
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

}  // namespace

SummaryFiles writeSummary(const std::filesystem::path& dir) {
  const StudyMeta meta = readMeta(dir / "study.json");
  const Table t = readTable(dir / "trials.csv");
  const int status = t.column("status");
  const std::vector<std::string> tasks{"valve", "hotstab"};
  // A task counts where it ran, or where the trial died before any task could report.
  const auto ran = [&](const std::vector<std::string>& row, const std::string& task) {
    return !row[t.column(task + "_success")].empty() || row[status] == "error" || row[status] == "crashed";
  };
  const auto taskOk = [&](const std::vector<std::string>& row, const std::string& task) { return row[t.column(task + "_success")] == "1"; };
  const auto trialOk = [&](const std::vector<std::string>& row) { return row[status] == "ok"; };
  bool taskSeen[2] = {false, false};
  for (const auto& row : t.rows)
    for (int k = 0; k < 2; ++k) taskSeen[k] = taskSeen[k] || !row[t.column(tasks[k] + "_success")].empty();

  json s;
  s["study"] = meta.name;
  s["study_hash"] = meta.hash;
  s["trials"] = t.rows.size();
  std::map<std::string, int> statuses;
  for (const auto& row : t.rows) statuses[row[status]]++;
  s["status"] = statuses;
  int overall = 0;
  for (const auto& row : t.rows) overall += trialOk(row);
  s["overall"] = rate(overall, static_cast<int>(t.rows.size()));
  for (int k = 0; k < 2; ++k) {
    if (!taskSeen[k]) continue;
    int n = 0, ok = 0;
    std::vector<double> ee, target;
    for (const auto& row : t.rows) {
      if (!ran(row, tasks[k])) continue;
      ++n;
      ok += taskOk(row, tasks[k]);
      if (const std::string& e = row[t.column(tasks[k] + "_ee_error_m")]; !e.empty()) ee.push_back(std::stod(e));
      if (const std::string& e = row[t.column(tasks[k] + "_target_error_m")]; !e.empty()) target.push_back(std::stod(e));
    }
    s["tasks"][tasks[k]] = rate(ok, n);
    s["tasks"][tasks[k]]["ee_error_m"] = distribution(ee);
    s["tasks"][tasks[k]]["target_error_m"] = distribution(target);
  }
  // Per factor: levels for categorical factors, five equal-width bins for numeric ones.
  for (const auto& [key, dist] : meta.factors) {
    const int c = t.column(key);
    const bool numeric = dist == "uniform" || dist == "normal" || dist == "truncated_normal";
    std::map<std::string, std::vector<const std::vector<std::string>*>> groups;
    std::vector<std::pair<double, double>> binRanges;
    if (numeric && !t.rows.empty()) {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& row : t.rows) {
        lo = std::min(lo, std::stod(row[c]));
        hi = std::max(hi, std::stod(row[c]));
      }
      const int bins = 5;
      const double width = hi > lo ? (hi - lo) / bins : 1.0;
      for (const auto& row : t.rows) {
        const int b = std::min(bins - 1, static_cast<int>((std::stod(row[c]) - lo) / width));
        char label[64];
        std::snprintf(label, sizeof label, "%d", b);
        groups[label].push_back(&row);
      }
      for (int b = 0; b < bins; ++b) binRanges.emplace_back(lo + b * width, lo + (b + 1) * width);
    } else {
      for (const auto& row : t.rows) groups[row[c]].push_back(&row);
    }
    json levels = json::array();
    for (const auto& [label, members] : groups) {
      int ok = 0;
      for (const auto* row : members) ok += trialOk(*row);
      json level = rate(ok, static_cast<int>(members.size()));
      if (numeric) {
        const auto& r = binRanges[std::stoi(label)];
        level["bin"] = {r.first, r.second};
      } else {
        level["level"] = label;
      }
      for (int k = 0; k < 2; ++k) {
        if (!taskSeen[k]) continue;
        int n = 0, tk = 0;
        std::vector<double> ee;
        for (const auto* row : members) {
          if (!ran(*row, tasks[k])) continue;
          ++n;
          tk += taskOk(*row, tasks[k]);
          if (const std::string& e = (*row)[t.column(tasks[k] + "_ee_error_m")]; !e.empty()) ee.push_back(std::stod(e));
        }
        level["tasks"][tasks[k]] = rate(tk, n);
        level["tasks"][tasks[k]]["ee_error_m"] = distribution(ee);
      }
      levels.push_back(level);
    }
    if (numeric) {
      std::sort(levels.begin(), levels.end(), [](const json& a, const json& b) { return a["bin"][0] < b["bin"][0]; });
    }
    s["factors"][key] = {{"distribution", dist}, {"levels", levels}};
  }
  // Failures ranked: by task, phase and reason (errors and crashes by their message).
  std::map<std::tuple<std::string, std::string, std::string>, int> failures;
  for (const auto& row : t.rows) {
    if (row[status] == "error" || row[status] == "crashed") {
      failures[{"-", row[status], row[t.column("error")]}]++;
      continue;
    }
    for (int k = 0; k < 2; ++k)
      if (row[t.column(tasks[k] + "_success")] == "0")
        failures[{tasks[k], row[t.column(tasks[k] + "_failed_phase")], row[t.column(tasks[k] + "_reason")]}]++;
  }
  std::vector<std::pair<int, std::tuple<std::string, std::string, std::string>>> ranked;
  for (const auto& [what, n] : failures) ranked.emplace_back(n, what);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  s["failures"] = json::array();
  for (const auto& [n, what] : ranked)
    s["failures"].push_back({{"task", std::get<0>(what)}, {"phase", std::get<1>(what)}, {"reason", std::get<2>(what)}, {"count", n}});

  SummaryFiles files{dir / "summary.json", dir / "summary.md", static_cast<int>(t.rows.size())};
  std::ofstream(files.json) << s.dump(2) << "\n";

  std::ostringstream md;
  md << "# Study " << meta.name << "\n\n" << t.rows.size() << " trials";
  for (const auto& [st, n] : statuses) md << ", " << n << " " << st;
  md << ". Success rates with Wilson 95% intervals; errors in mm (end-effector, true minus believed).\n\n";
  md << "| task | success | ee error median | ee error p90 | target error median |\n|---|---|---|---|---|\n";
  md << "| all (trial) | " << percent(s["overall"]) << " | | | |\n";
  for (const auto& task : tasks) {
    if (!s["tasks"].contains(task)) continue;
    const json& r = s["tasks"][task];
    md << "| " << task << " | " << percent(r) << " | " << millimetres(r["ee_error_m"], "median") << " | " << millimetres(r["ee_error_m"], "p90")
       << " | " << millimetres(r["target_error_m"], "median") << " |\n";
  }
  for (const auto& [key, dist] : meta.factors) {
    md << "\n## " << key << " (" << dist << ")\n\n| value | trials | success |";
    for (const auto& task : tasks)
      if (s["tasks"].contains(task)) md << " " << task << " | " << task << " ee error median |";
    md << "\n|---|---|---|";
    for (const auto& task : tasks)
      if (s["tasks"].contains(task)) md << "---|---|";
    md << "\n";
    for (const json& level : s["factors"][key]["levels"]) {
      std::string label;
      if (level.contains("bin")) {
        char b[64];
        std::snprintf(b, sizeof b, "%.4g … %.4g", level["bin"][0].get<double>(), level["bin"][1].get<double>());
        label = b;
      } else {
        label = level["level"];
      }
      md << "| " << label << " | " << level["n"].get<int>() << " | " << percent(level) << " |";
      for (const auto& task : tasks)
        if (s["tasks"].contains(task)) md << " " << percent(level["tasks"][task]) << " | " << millimetres(level["tasks"][task]["ee_error_m"], "median") << " |";
      md << "\n";
    }
  }
  md << "\n## Failures, most frequent first\n\n";
  if (s["failures"].empty()) md << "None.\n";
  else md << "| count | task | phase | reason |\n|---|---|---|---|\n";
  for (const json& f : s["failures"])
    md << "| " << f["count"].get<int>() << " | " << f["task"].get<std::string>() << " | " << f["phase"].get<std::string>() << " | "
       << f["reason"].get<std::string>() << " |\n";
  std::ofstream(files.markdown) << md.str();
  return files;
}

bool writePlots(const std::filesystem::path& dir, const std::filesystem::path& dataDir) {
  const std::filesystem::path script = dataDir / "scripts" / "plot_study.py";
  const std::string command = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "'";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "panelsim: warning: no plots for %s (%s failed; is python3-matplotlib installed?)\n", dir.c_str(), script.c_str());
    return false;
  }
  return true;
}

}  // namespace panelsim::study
