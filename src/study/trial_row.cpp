#include "study/trial_row.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/csv.hpp"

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
const char* kTaskColumns[] = {"success", "failed_phase", "reason", "duration_s", "ee_error_m", "target_error_m"};

std::vector<std::string> taskFields(const TaskColumns& t) {
  return {t.success, t.failedPhase, t.reason, t.duration, t.believedError, t.targetError};
}
}  // namespace

std::vector<std::string> csvHeader(const StudySpec& spec) {
  std::vector<std::string> h{"index", "seed"};
  for (const Factor& f : spec.factors) h.push_back(f.keyPath);
  h.push_back("status");
  h.push_back("error");
  for (const char* task : {"valve", "hotstab"})
    for (const char* c : kTaskColumns) h.push_back(std::string(task) + "_" + c);
  h.push_back("hotstab_insertion_force_n");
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
  fields.push_back(row.insertionForce);
  fields.push_back(row.simulatedTime);
  fields.push_back(row.wallTime);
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

TrialRow parseRow(const StudySpec& spec, const std::string& line) {
  const std::vector<std::string> f = splitCsvLine(line);
  if (f.size() != csvHeader(spec).size()) throw std::runtime_error("a row of " + std::to_string(f.size()) + " fields does not fit this study");
  TrialRow r;
  std::size_t i = 0;
  r.index = std::stoull(f[i++]);
  r.seed = std::stoull(f[i++]);
  for (std::size_t k = 0; k < spec.factors.size(); ++k) r.factors.push_back(f[i++]);
  const std::string status = f[i++];
  r.status = status == "ok" ? TrialStatus::Ok : status == "failed" ? TrialStatus::Failed : status == "error" ? TrialStatus::Error : TrialStatus::Crashed;
  r.error = f[i++];
  for (TaskColumns* t : {&r.valve, &r.hotstab}) {
    t->success = f[i++];
    t->failedPhase = f[i++];
    t->reason = f[i++];
    t->duration = f[i++];
    t->believedError = f[i++];
    t->targetError = f[i++];
  }
  r.insertionForce = f[i++];
  r.simulatedTime = f[i++];
  r.wallTime = f[i++];
  return r;
}

TrialRow rowFromResult(std::uint64_t index, std::uint64_t seed, std::vector<std::string> factors, const trial::TrialResult& result) {
  TrialRow row;
  row.index = index;
  row.seed = seed;
  row.factors = std::move(factors);
  row.status = result.success() ? TrialStatus::Ok : TrialStatus::Failed;
  row.simulatedTime = core::formatNumber(result.simulatedTime);
  for (const trial::TaskOutcome& t : result.tasks) {
    TaskColumns& c = t.task == "valve" ? row.valve : row.hotstab;
    c.success = t.success ? "1" : "0";
    c.failedPhase = t.failedPhase;
    c.reason = t.reason;
    c.duration = core::formatNumber(t.duration);
    if (t.task == "hotstab") row.insertionForce = core::formatNumber(t.peakInsertionForce);
    double believed = -1.0, target = -1.0;
    for (const trial::WaypointError& e : result.waypointErrors) {
      if (e.task != t.task) continue;
      believed = std::max(believed, e.believedError);
      if (e.waypoint == "manipulation") target = e.targetError;
    }
    if (believed >= 0) c.believedError = core::formatNumber(believed);
    if (target >= 0) c.targetError = core::formatNumber(target);
  }
  return row;
}

}  // namespace panelsim::study
