#include "sim/timeseries.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <unordered_map>

#include "core/error.hpp"

namespace panelsim::sim {
namespace {

const char* kPoseFields[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};

const char* graspName(model::GraspTarget g) {
  return g == model::GraspTarget::Valve ? "valve" : g == model::GraspTarget::HotStab ? "hotstab" : "none";
}

void printPose(FILE* f, const core::Pose& M) {
  const Eigen::Quaterniond q(M.linear());
  std::fprintf(f, ",%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", M.translation().x(), M.translation().y(), M.translation().z(), q.x(), q.y(), q.z(), q.w());
}

std::vector<std::string> header(const model::ArmModel& arm) {
  std::vector<std::string> h{"time", "task", "phase"};
  for (const char* prefix : {"true_", "est_", "cmd_"})
    for (int i = 0; i < arm.dof(); ++i) h.push_back(prefix + arm.armJoint(i).name);
  for (const char* c : {"true_jaw", "gripper_cmd", "wrist_current_A", "ee_error_m", "base_dx_m", "base_dy_m", "base_dz_m", "valve_angle_rad",
                        "connector_depth_m", "detections", "grasp", "est_jaw"})
    h.push_back(c);
  for (const char* body : {"vehicle_", "connector_"})
    for (const char* f : kPoseFields) h.push_back(body + std::string(f));
  for (const char* c : {"water_vx_mps", "water_vy_mps", "water_vz_mps"}) h.push_back(c);
  for (const char* f : kPoseFields) h.push_back("believed_object_" + std::string(f));
  for (const char* c : {"target_x_m", "target_y_m", "target_z_m"}) h.push_back(c);
  return h;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char ch : line) {
    if (ch == ',') out.emplace_back();
    else if (ch != '\r') out.back() += ch;
  }
  return out;
}

// One data line's fields by column name, with errors located at the line and column.
class Fields {
 public:
  Fields(const std::string& file, int line, const std::vector<std::string>& names, const std::vector<int>& columnOf, std::vector<std::string> values)
      : file_(file), line_(line), names_(names), columnOf_(columnOf), values_(std::move(values)) {}
  const std::string& text(int column) const { return values_[columnOf_[column]]; }
  bool empty(int column) const { return text(column).empty(); }
  double number(int column) const {
    const std::string& s = text(column);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      throw core::InputError({file_, line_}, names_[column], "'" + s + "' is not a number");
    }
    return v;
  }
  core::Pose pose(int first) const {
    const core::Vec3 t(number(first), number(first + 1), number(first + 2));
    Eigen::Quaterniond q(number(first + 6), number(first + 3), number(first + 4), number(first + 5));
    if (std::abs(q.norm() - 1.0) > 1e-3) throw core::InputError({file_, line_}, names_[first + 3], "not a unit quaternion");
    return core::poseFromRt(q.normalized().toRotationMatrix(), t);
  }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& names_;
  const std::vector<int>& columnOf_;
  std::vector<std::string> values_;
};

}  // namespace

void writeTimeseries(const std::filesystem::path& file, const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.c_str(), "w"), std::fclose);
  if (!f) throw core::InputError({file.string(), 0}, "", "cannot write");
  const std::vector<std::string> names = header(arm);
  for (std::size_t i = 0; i < names.size(); ++i) std::fprintf(f.get(), "%s%s", i ? "," : "", names[i].c_str());
  std::fprintf(f.get(), "\n");
  for (const TimeseriesRow& r : rows) {
    std::fprintf(f.get(), "%.3f,%s,%s", r.time, r.robot.task.c_str(), r.robot.phase.c_str());
    for (int i = 0; i < arm.dof(); ++i) std::fprintf(f.get(), ",%.6f", r.trueJoints[i]);
    for (int i = 0; i < arm.dof(); ++i) std::fprintf(f.get(), ",%.6f", i < r.robot.estimatedJoints.size() ? r.robot.estimatedJoints[i] : 0.0);
    for (int i = 0; i < arm.dof(); ++i)
      std::fprintf(f.get(), ",%.5f", i < r.robot.commands.jointVelocity.size() ? r.robot.commands.jointVelocity[i] : 0.0);
    std::fprintf(f.get(), ",%.6f,%.3f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%s,%.6f", r.trueJaw, r.robot.commands.gripper, r.wristCurrent, r.eeError,
                 r.baseDisplacement.x(), r.baseDisplacement.y(), r.baseDisplacement.z(), r.valveAngle, r.connectorDepth, r.detections,
                 graspName(r.grasp), r.robot.estimatedJaw);
    printPose(f.get(), r.wMa);
    printPose(f.get(), r.wMh);
    std::fprintf(f.get(), ",%.5f,%.5f,%.5f", r.waterVelocity.x(), r.waterVelocity.y(), r.waterVelocity.z());
    if (r.robot.bMo) printPose(f.get(), *r.robot.bMo);
    else std::fprintf(f.get(), ",,,,,,,");
    if (r.robot.target) std::fprintf(f.get(), ",%.6f,%.6f,%.6f\n", r.robot.target->x(), r.robot.target->y(), r.robot.target->z());
    else std::fprintf(f.get(), ",,,\n");
  }
}

std::vector<TimeseriesRow> readTimeseries(const std::filesystem::path& file, const model::ArmModel& arm) {
  std::ifstream in(file);
  const std::string where = file.string();
  if (!in) throw core::InputError({where, 0}, "", "missing: not a `panelsim run` folder, or its timeseries was deleted");
  const std::vector<std::string> names = header(arm);
  std::string line;
  if (!std::getline(in, line)) throw core::InputError({where, 1}, "", "empty: no header");
  // The file's columns may come in any order; every column this arm's header names must be there.
  std::unordered_map<std::string, int> position;
  const std::vector<std::string> found = splitFields(line);
  for (std::size_t i = 0; i < found.size(); ++i) position[found[i]] = static_cast<int>(i);
  std::vector<int> columnOf;
  for (const std::string& n : names) {
    const auto it = position.find(n);
    if (it == position.end()) throw core::InputError({where, 1}, n, "missing column (a timeseries of another arm, or of an older panelsim)");
    columnOf.push_back(it->second);
  }
  const int dof = arm.dof();
  const int scalars = 3 + 3 * dof;  // the first column after the joints
  std::vector<TimeseriesRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> values = splitFields(line);
    if (values.size() != found.size()) {
      throw core::InputError({where, number}, "", std::to_string(values.size()) + " fields where the header has " + std::to_string(found.size()));
    }
    const Fields f(where, number, names, columnOf, std::move(values));
    TimeseriesRow r;
    r.time = f.number(0);
    r.robot.task = f.text(1);
    r.robot.phase = f.text(2);
    r.trueJoints.resize(dof);
    r.robot.estimatedJoints.resize(dof);
    r.robot.commands.jointVelocity.resize(dof);
    for (int i = 0; i < dof; ++i) {
      r.trueJoints[i] = f.number(3 + i);
      r.robot.estimatedJoints[i] = f.number(3 + dof + i);
      r.robot.commands.jointVelocity[i] = f.number(3 + 2 * dof + i);
    }
    int c = scalars;
    r.trueJaw = f.number(c++);
    r.robot.commands.gripper = f.number(c++);
    r.wristCurrent = f.number(c++);
    r.eeError = f.number(c++);
    for (int k = 0; k < 3; ++k) r.baseDisplacement[k] = f.number(c++);
    r.valveAngle = f.number(c++);
    r.connectorDepth = f.number(c++);
    r.detections = static_cast<int>(f.number(c++));
    const std::string& grasp = f.text(c++);
    if (grasp != "none" && grasp != "valve" && grasp != "hotstab") throw core::InputError({where, number}, "grasp", "'" + grasp + "' is not none, valve or hotstab");
    r.grasp = grasp == "valve" ? model::GraspTarget::Valve : grasp == "hotstab" ? model::GraspTarget::HotStab : model::GraspTarget::None;
    r.robot.estimatedJaw = f.number(c++);
    r.wMa = f.pose(c);
    c += 7;
    r.wMh = f.pose(c);
    c += 7;
    for (int k = 0; k < 3; ++k) r.waterVelocity[k] = f.number(c++);
    if (!f.empty(c)) r.robot.bMo = f.pose(c);
    c += 7;
    if (!f.empty(c)) r.robot.target = core::Vec3(f.number(c), f.number(c + 1), f.number(c + 2));
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw core::InputError({where, 2}, "", "no rows: the run recorded nothing");
  return rows;
}

}  // namespace panelsim::sim
