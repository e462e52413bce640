#include "planning/trajectory.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace panelsim::planning {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string jointList(const model::ArmModel& arm) {
  std::string names;
  for (int i = 0; i < arm.dof(); ++i) names += (names.empty() ? "" : ", ") + arm.armJoint(i).name;
  if (arm.gripperJoint >= 0) names += " and optionally " + arm.joints[arm.gripperJoint].name;
  return names;
}

// An error about one column (of the header, or of one sample).
using ColumnError = std::function<core::InputError(const std::string& column, const std::string& why)>;

// What each column is: -1 time, 0..dof-1 the arm joints, dof the gripper. Sets hasJaw.
std::vector<int> columnRoles(const std::vector<std::string>& header, const model::ArmModel& arm, const ColumnError& error, bool& hasJaw) {
  const int dof = arm.dof();
  std::vector<int> role;
  std::vector<bool> seen(dof + 2, false);
  for (const auto& column : header) {
    int r = -2;
    if (column == "time") r = -1;
    for (int i = 0; i < dof; ++i)
      if (arm.armJoint(i).name == column) r = i;
    if (arm.gripperJoint >= 0 && arm.joints[arm.gripperJoint].name == column) r = dof;
    if (r == -2) {
      const int j = arm.jointIndex(column);
      if (j >= 0 && arm.joints[j].mimicOf >= 0) {
        throw error(column, "follows " + arm.joints[arm.joints[j].mimicOf].name + " (a mimic joint): give that column instead");
      }
      if (j >= 0) throw error(column, "is a fixed joint of " + arm.source + ": not a column");
      throw error(column, std::string(column.empty() ? "an empty column name" : "unknown joint") + " (the columns are time and " + jointList(arm) + ")");
    }
    if (seen[r + 1]) throw error(column, "appears twice");
    seen[r + 1] = true;
    role.push_back(r);
  }
  if (!seen[0]) throw error("time", "missing column (the columns are time and " + jointList(arm) + ")");
  for (int i = 0; i < dof; ++i)
    if (!seen[i + 1]) throw error(arm.armJoint(i).name, "missing column");
  hasJaw = arm.gripperJoint >= 0 && seen[dof + 1];
  return role;
}

// One sample, its values in the header's order (finite numbers): within the joints' limits, its
// time after the last one's.
void appendSample(Trajectory& t, const model::ArmModel& arm, const std::vector<int>& role, const std::vector<std::string>& header,
                  const std::vector<double>& values, double jaw, const ColumnError& error) {
  const int dof = arm.dof();
  ArmState s{model::JointVector::Zero(dof), jaw};
  double time = 0.0;
  for (std::size_t c = 0; c < values.size(); ++c) {
    const double v = values[c];
    const int r = role[c];
    if (r == -1) {
      time = v;
      continue;
    }
    const model::Joint& joint = r < dof ? arm.armJoint(r) : arm.joints[arm.gripperJoint];
    if (v < joint.lower - 1e-9 || v > joint.upper + 1e-9) {
      throw error(header[c], core::formatNumber(v) + " is past the joint's limits [" + core::formatNumber(joint.lower) + ", " +
                                 core::formatNumber(joint.upper) + "]");
    }
    (r < dof ? s.q[r] : s.jaw) = v;
  }
  if (!t.time.empty() && time <= t.time.back()) {
    throw error("time", "must increase from row to row (" + core::formatNumber(time) + " after " + core::formatNumber(t.time.back()) + ")");
  }
  t.time.push_back(time);
  t.states.push_back(s);
}

}  // namespace

Trajectory readTrajectory(const std::filesystem::path& file, const model::ArmModel& arm, double jaw) {
  const std::string name = file.string();
  core::checkInputFile(file, core::kMaxTrajectoryBytes, "a trajectory file");
  std::ifstream in(file);
  if (!in) throw core::InputError({name, 0}, "", "cannot open the trajectory file");
  Trajectory t;
  t.source = name;
  std::vector<int> role;
  std::vector<std::string> header;
  int headerLine = 0;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto cells = splitCsv(line);
    const ColumnError error = [&](const std::string& column, const std::string& why) { return core::InputError({name, lineNo}, column, why); };
    if (header.empty()) {
      header = cells;
      headerLine = lineNo;
      role = columnRoles(header, arm, error, t.hasJaw);
      continue;
    }
    if (cells.size() != header.size()) {
      throw core::InputError({name, lineNo}, "", "expected " + std::to_string(header.size()) + " values, got " + std::to_string(cells.size()));
    }
    std::vector<double> values;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size()) throw error(header[c], "'" + cells[c] + "' is not a number");
      if (!std::isfinite(v)) throw error(header[c], "must be a finite number, got " + cells[c]);
      values.push_back(v);
    }
    appendSample(t, arm, role, header, values, jaw, error);
    t.lines.push_back(lineNo);
  }
  if (header.empty()) throw core::InputError({name, 0}, "", "empty: expected a header line (time and " + jointList(arm) + ")");
  if (t.time.empty()) throw core::InputError({name, headerLine}, "", "no samples after the header");
  return t;
}

Trajectory trajectoryFromSamples(const std::string& source, const model::ArmModel& arm, const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& samples, double jaw) {
  Trajectory t;
  t.source = source;
  const std::vector<int> role = columnRoles(
      columns, arm, [&](const std::string& column, const std::string& why) { return core::InputError({}, source + " column " + column, why); }, t.hasJaw);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::string row = source + "[" + std::to_string(k) + "]";
    const ColumnError error = [&](const std::string& column, const std::string& why) { return core::InputError({}, row + "." + column, why); };
    if (samples[k].size() != columns.size()) {
      throw core::InputError({}, row, "expected " + std::to_string(columns.size()) + " values, got " + std::to_string(samples[k].size()));
    }
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (!std::isfinite(samples[k][c])) throw error(columns[c], "must be a finite number, got " + core::formatNumber(samples[k][c]));
    appendSample(t, arm, role, columns, samples[k], jaw, error);
    t.lines.push_back(static_cast<int>(k));
  }
  if (t.time.empty()) throw core::InputError({}, source, "no samples");
  return t;
}

void writeTrajectory(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<double>& time,
                     const std::vector<ArmState>& states, bool withJaw) {
  std::ofstream out(file);
  if (!out) throw core::InputError({file.string(), 0}, "", "cannot write the trajectory file");
  out << "time";
  for (int i = 0; i < arm.dof(); ++i) out << "," << arm.armJoint(i).name;
  if (withJaw && arm.gripperJoint >= 0) out << "," << arm.joints[arm.gripperJoint].name;
  out << "\n";
  out.precision(17);
  for (std::size_t k = 0; k < states.size(); ++k) {
    out << time[k];
    for (int i = 0; i < arm.dof(); ++i) out << "," << states[k].q[i];
    if (withJaw && arm.gripperJoint >= 0) out << "," << states[k].jaw;
    out << "\n";
  }
}

std::vector<double> timesAlong(const std::vector<model::JointVector>& path, double maxJointVelocity) {
  std::vector<double> t;
  for (std::size_t i = 0; i < path.size(); ++i)
    t.push_back(i == 0 ? 0.0 : t.back() + (path[i] - path[i - 1]).cwiseAbs().maxCoeff() / maxJointVelocity);
  // Coincident states would give equal times, which a trajectory file may not have.
  for (std::size_t i = 1; i < t.size(); ++i) t[i] = std::max(t[i], t[i - 1] + 1e-6);
  return t;
}

std::optional<TrajectoryContact> firstContact(const Scene& scene, const Trajectory& trajectory, double resolution) {
  const auto c = verifyPath(scene, trajectory.states, resolution);
  if (!c) return std::nullopt;
  TrajectoryContact out;
  out.contact = c->contact;
  out.foundContinuously = c->foundContinuously;
  if (c->segment < 0) {
    out.time = trajectory.time.front();
    out.atSample = true;
    return out;
  }
  const double t0 = trajectory.time[c->segment], t1 = trajectory.time[c->segment + 1];
  out.time = t0 + c->fraction * (t1 - t0);
  out.atSample = c->fraction >= 1.0;
  return out;
}

}  // namespace panelsim::planning
