#include "study/trial_row.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/csv.hpp"
#include "study/merge.hpp"

namespace panelsim::study {

const char* statusName(TrialStatus s) {
  switch (s) {
    case TrialStatus::Ok: return "ok";
    case TrialStatus::Failed: return "failed";
    case TrialStatus::Error: return "error";
    default: return "crashed";
  }
}

namespace {
const char* const kTasks[] = {"valve", "hotstab"};
const char* const kTaskColumns[] = {"success", "failed_phase", "reason", "duration_s", "ee_error_m", "target_error_m"};
const char kInsertionForce[] = "hotstab_insertion_force_n";

// Numbers are written in the shortest form that reads back the same, so a row read and written
// again is the same text; the wall time to the millisecond (the parent measures it).
std::string number(const std::optional<double>& v) { return v ? core::formatNumber(*v) : ""; }
std::string milliseconds(const std::optional<double>& v) {
  if (!v) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", *v);
  return buffer;
}

std::vector<std::string> taskFields(const TaskColumns& t) {
  return {t.success ? (*t.success ? "1" : "0") : "", t.failedPhase, t.reason, number(t.duration), number(t.believedError), number(t.targetError)};
}

int columnOf(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

// The fields of one row, read by column name.
class Fields {
 public:
  Fields(const RowLayout& layout, std::vector<std::string> fields) : layout_(layout), f_(std::move(fields)) {}
  const std::string& text(const std::string& column) const {
    static const std::string absent;
    const int c = columnOf(layout_.header, column);
    return c < 0 ? absent : f_[static_cast<std::size_t>(c)];
  }
  std::optional<double> number(const std::string& column) const {
    const std::string& t = text(column);
    if (t.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE) throw std::runtime_error(column + ": '" + t + "' is not a number");
    return v;
  }
  std::uint64_t count(const std::string& column) const {
    const std::string& t = text(column);
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) throw std::runtime_error(column + ": '" + t + "' is not a count");
    return std::stoull(t);
  }
  std::optional<bool> flag(const std::string& column) const {
    const std::string& t = text(column);
    if (t.empty()) return std::nullopt;
    if (t != "0" && t != "1") throw std::runtime_error(column + ": '" + t + "' is not 0 or 1");
    return t == "1";
  }

 private:
  const RowLayout& layout_;
  std::vector<std::string> f_;
};

TrialStatus statusOf(const std::string& text) {
  for (const TrialStatus s : {TrialStatus::Ok, TrialStatus::Failed, TrialStatus::Error, TrialStatus::Crashed})
    if (text == statusName(s)) return s;
  throw std::runtime_error("status: '" + text + "' is not one of ok, failed, error, crashed");
}
}  // namespace

std::vector<std::string> csvHeader(const StudySpec& spec) {
  std::vector<std::string> h{"index", "seed"};
  for (const Factor& f : spec.factors) h.push_back(f.keyPath);
  h.push_back("status");
  h.push_back("error");
  for (const char* task : kTasks)
    for (const char* c : kTaskColumns) h.push_back(std::string(task) + "_" + c);
  h.push_back(kInsertionForce);
  h.push_back("simulated_time_s");
  h.push_back("wall_time_s");
  return h;
}

std::string formatRow(const TrialRow& row) {
  std::vector<std::string> fields{std::to_string(row.index), std::to_string(row.seed)};
  fields.insert(fields.end(), row.factors.begin(), row.factors.end());
  fields.push_back(statusName(row.status));
  fields.push_back(row.error);
  for (const TaskColumns* t : {&row.valve, &row.hotstab})
    for (auto& f : taskFields(*t)) fields.push_back(f);
  fields.push_back(number(row.insertionForce));
  fields.push_back(number(row.simulatedTime));
  fields.push_back(milliseconds(row.wallTime));
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + core::csvField(fields[i]);
  return line + "\n";
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.push_back(field);
      field.clear();
    } else if (ch != '\n' && ch != '\r') {
      field += ch;
    }
  }
  out.push_back(field);
  return out;
}

RowLayout RowLayout::of(const std::vector<std::string>& header) {
  RowLayout layout;
  layout.header = header;
  std::vector<std::string> required{"index", "seed", "status", "error", "simulated_time_s", "wall_time_s"};
  for (const char* task : kTasks)
    for (const char* c : kTaskColumns) required.push_back(std::string(task) + "_" + c);
  for (const std::string& name : required)
    if (columnOf(header, name) < 0) throw std::runtime_error("the header has no column '" + name + "'");
  const int seed = columnOf(header, "seed"), status = columnOf(header, "status");
  if (status < seed) throw std::runtime_error("the header's 'status' comes before 'seed'");
  layout.factorKeys.assign(header.begin() + seed + 1, header.begin() + status);
  return layout;
}

TrialRow parseRow(const RowLayout& layout, const std::string& line) {
  std::vector<std::string> split = splitCsvLine(line);
  if (split.size() != layout.header.size()) throw std::runtime_error("a row of " + std::to_string(split.size()) + " fields does not fit this study");
  const Fields f(layout, std::move(split));
  TrialRow r;
  r.index = f.count("index");
  r.seed = f.count("seed");
  for (const std::string& key : layout.factorKeys) r.factors.push_back(f.text(key));
  r.status = statusOf(f.text("status"));
  r.error = f.text("error");
  for (const char* name : kTasks) {
    const std::string task = name;
    TaskColumns& t = r.task(task);
    t.success = f.flag(task + "_success");
    t.failedPhase = f.text(task + "_failed_phase");
    t.reason = f.text(task + "_reason");
    t.duration = f.number(task + "_duration_s");
    t.believedError = f.number(task + "_ee_error_m");
    t.targetError = f.number(task + "_target_error_m");
  }
  r.insertionForce = f.number(kInsertionForce);
  r.simulatedTime = f.number("simulated_time_s");
  r.wallTime = f.number("wall_time_s");
  return r;
}

TrialTable readTrials(const std::filesystem::path& trialsCsv) {
  const std::vector<std::string> lines = sortedRows(trialsCsv);
  TrialTable table;
  try {
    table.layout = RowLayout::of(splitCsvLine(lines.front()));
  } catch (const std::runtime_error& e) {
    throw core::InputError({trialsCsv.string(), 1}, "", e.what());
  }
  for (std::size_t i = 1; i < lines.size(); ++i) {
    try {
      table.rows.push_back(parseRow(table.layout, lines[i]));
    } catch (const std::runtime_error& e) {
      throw core::InputError({trialsCsv.string(), 0}, "", "the row of trial " + lines[i].substr(0, lines[i].find(',')) + ": " + e.what());
    }
  }
  return table;
}

TrialRow rowFromResult(std::uint64_t index, std::uint64_t seed, std::vector<std::string> factors, const trial::TrialResult& result) {
  TrialRow row;
  row.index = index;
  row.seed = seed;
  row.factors = std::move(factors);
  row.status = result.success() ? TrialStatus::Ok : TrialStatus::Failed;
  row.simulatedTime = result.simulatedTime;
  for (const trial::TaskOutcome& t : result.tasks) {
    TaskColumns& c = row.task(t.task);
    c.success = t.success;
    c.failedPhase = t.failedPhase;
    c.reason = t.reason;
    c.duration = t.duration;
    if (t.task == "hotstab") row.insertionForce = t.peakInsertionForce;
    double believed = -1.0, target = -1.0;
    for (const trial::WaypointError& e : result.waypointErrors) {
      if (e.task != t.task) continue;
      believed = std::max(believed, e.believedError);
      if (e.waypoint == "manipulation") target = e.targetError;
    }
    if (believed >= 0) c.believedError = believed;
    if (target >= 0) c.targetError = target;
  }
  return row;
}

}  // namespace panelsim::study
