#include "planning/trajectory.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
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

}  // namespace

Trajectory readTrajectory(const std::filesystem::path& file, const model::ArmModel& arm, double jaw) {
  const std::string name = file.string();
  core::checkInputFile(file, core::kMaxTrajectoryBytes, "a trajectory file");
  std::ifstream in(file);
  if (!in) throw core::InputError({name, 0}, "", "cannot open the trajectory file");
  Trajectory t;
  t.source = name;
  const int dof = arm.dof();
  // Column roles: -1 time, 0..dof-1 arm joints, dof the gripper.
  std::vector<int> role;
  std::vector<std::string> header;
  int headerLine = 0;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto cells = splitCsv(line);
    if (header.empty()) {
      header = cells;
      headerLine = lineNo;
      std::vector<bool> seen(dof + 2, false);
      for (const auto& column : header) {
        const auto error = [&](const std::string& why) { return core::InputError({name, lineNo}, column, why); };
        int r = -2;
        if (column == "time") r = -1;
        for (int i = 0; i < dof; ++i)
          if (arm.armJoint(i).name == column) r = i;
        if (arm.gripperJoint >= 0 && arm.joints[arm.gripperJoint].name == column) r = dof;
        if (r == -2) {
          const int j = arm.jointIndex(column);
          if (j >= 0 && arm.joints[j].mimicOf >= 0) {
            throw error("follows " + arm.joints[arm.joints[j].mimicOf].name + " (a mimic joint): give that column instead");
          }
          if (j >= 0) throw error("is a fixed joint of " + arm.source + ": not a column");
          throw error(std::string(column.empty() ? "an empty column name" : "unknown joint") + " (the columns are time and " + jointList(arm) + ")");
        }
        if (seen[r + 1]) throw error("appears twice");
        seen[r + 1] = true;
        role.push_back(r);
      }
      if (!seen[0]) throw core::InputError({name, lineNo}, "time", "missing column (the columns are time and " + jointList(arm) + ")");
      for (int i = 0; i < dof; ++i)
        if (!seen[i + 1]) throw core::InputError({name, lineNo}, arm.armJoint(i).name, "missing column");
      t.hasJaw = arm.gripperJoint >= 0 && seen[dof + 1];
      continue;
    }
    if (cells.size() != header.size()) {
      throw core::InputError({name, lineNo}, "", "expected " + std::to_string(header.size()) + " values, got " + std::to_string(cells.size()));
    }
    ArmState s{model::JointVector::Zero(dof), jaw};
    double time = 0.0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto error = [&](const std::string& why) { return core::InputError({name, lineNo}, header[c], why); };
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size()) throw error("'" + cells[c] + "' is not a number");
      if (!std::isfinite(v)) throw error("must be a finite number, got " + cells[c]);
      const int r = role[c];
      if (r == -1) {
        time = v;
        continue;
      }
      const model::Joint& joint = r < dof ? arm.armJoint(r) : arm.joints[arm.gripperJoint];
      if (v < joint.lower - 1e-9 || v > joint.upper + 1e-9) {
        throw error(core::formatNumber(v) + " is past the joint's limits [" + core::formatNumber(joint.lower) + ", " +
                    core::formatNumber(joint.upper) + "]");
      }
      (r < dof ? s.q[r] : s.jaw) = v;
    }
    if (!t.time.empty() && time <= t.time.back()) {
      throw core::InputError({name, lineNo}, "time", "must increase from row to row (" + core::formatNumber(time) + " after " +
                                                         core::formatNumber(t.time.back()) + ")");
    }
    t.time.push_back(time);
    t.states.push_back(s);
    t.lines.push_back(lineNo);
  }
  if (header.empty()) throw core::InputError({name, 0}, "", "empty: expected a header line (time and " + jointList(arm) + ")");
  if (t.time.empty()) throw core::InputError({name, headerLine}, "", "no samples after the header");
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
