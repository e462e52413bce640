#include "sim/timeseries.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>

#include "core/error.hpp"

namespace panelsim::sim {
namespace {

const char* kPoseFields[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};

const char* graspName(model::GraspTarget g) {
  return g == model::GraspTarget::Valve ? "valve" : g == model::GraspTarget::HotStab ? "hotstab" : "none";
}

// One column of timeseries.csv: its name and how a row gives its field, as a number written with
// `decimals` places (NaN: an empty field) or as text. The one table of the file's columns: the
// writer, the reader's header and timeseriesColumns all follow it.
struct Column {
  std::string name;
  int decimals = 6;
  std::function<double(const TimeseriesRow&)> number;
  std::function<std::string(const TimeseriesRow&)> text;  // set for the text columns
};

constexpr double kEmpty = std::numeric_limits<double>::quiet_NaN();

double component(const model::JointVector& v, int i) { return i < v.size() ? v[i] : 0.0; }

// x, y, z and the unit quaternion qx, qy, qz, qw of a pose, when there is one.
void addPose(std::vector<Column>& c, const std::string& prefix, std::function<std::optional<core::Pose>(const TimeseriesRow&)> pose) {
  for (int k = 0; k < 7; ++k) {
    c.push_back({prefix + kPoseFields[k], 6, [pose, k](const TimeseriesRow& r) {
                   const auto M = pose(r);
                   if (!M) return kEmpty;
                   if (k < 3) return M->translation()[k];
                   const Eigen::Quaterniond q(M->linear());
                   return k == 3 ? q.x() : k == 4 ? q.y() : k == 5 ? q.z() : q.w();
                 }, {}});
  }
}

std::vector<Column> columns(const model::ArmModel& arm) {
  using R = const TimeseriesRow&;
  std::vector<Column> c;
  c.push_back({"time", 3, [](R r) { return r.time; }, {}});
  c.push_back({"task", -1, {}, [](R r) { return r.robot.task; }});
  c.push_back({"phase", -1, {}, [](R r) { return r.robot.phase; }});
  for (int i = 0; i < arm.dof(); ++i) c.push_back({"true_" + arm.armJoint(i).name, 6, [i](R r) { return r.trueJoints[i]; }, {}});
  for (int i = 0; i < arm.dof(); ++i) c.push_back({"est_" + arm.armJoint(i).name, 6, [i](R r) { return component(r.robot.estimatedJoints, i); }, {}});
  for (int i = 0; i < arm.dof(); ++i) c.push_back({"cmd_" + arm.armJoint(i).name, 5, [i](R r) { return component(r.robot.commands.jointVelocity, i); }, {}});
  c.push_back({"true_jaw", 6, [](R r) { return r.trueJaw; }, {}});
  c.push_back({"gripper_cmd", 3, [](R r) { return r.robot.commands.gripper; }, {}});
  c.push_back({"wrist_current_A", 5, [](R r) { return r.wristCurrent; }, {}});
  c.push_back({"ee_error_m", 6, [](R r) { return r.eeError; }, {}});
  for (int k = 0; k < 3; ++k) c.push_back({std::string("base_d") + "xyz"[k] + "_m", 6, [k](R r) { return r.baseDisplacement[k]; }, {}});
  c.push_back({"valve_angle_rad", 6, [](R r) { return r.valveAngle; }, {}});
  c.push_back({"connector_depth_m", 6, [](R r) { return r.connectorDepth; }, {}});
  c.push_back({"insertion_force_n", 2, [](R r) { return r.insertionForce; }, {}});
  c.push_back({"detections", 0, [](R r) { return static_cast<double>(r.detections); }, {}});
  c.push_back({"grasp", -1, {}, [](R r) { return std::string(graspName(r.grasp)); }});
  c.push_back({"est_jaw", 6, [](R r) { return r.robot.estimatedJaw; }, {}});
  addPose(c, "vehicle_", [](R r) { return std::optional<core::Pose>(r.wMa); });
  addPose(c, "connector_", [](R r) { return std::optional<core::Pose>(r.wMh); });
  for (int k = 0; k < 3; ++k) c.push_back({std::string("water_v") + "xyz"[k] + "_mps", 5, [k](R r) { return r.waterVelocity[k]; }, {}});
  addPose(c, "believed_object_", [](R r) { return r.robot.bMo; });
  for (int k = 0; k < 3; ++k)
    c.push_back({std::string("target_") + "xyz"[k] + "_m", 6, [k](R r) { return r.robot.target ? (*r.robot.target)[k] : kEmpty; }, {}});
  return c;
}

std::vector<std::string> header(const model::ArmModel& arm) {
  std::vector<std::string> h;
  for (const Column& c : columns(arm)) h.push_back(c.name);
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
  const std::vector<Column> table = columns(arm);
  for (std::size_t i = 0; i < table.size(); ++i) std::fprintf(f.get(), "%s%s", i ? "," : "", table[i].name.c_str());
  std::fprintf(f.get(), "\n");
  for (const TimeseriesRow& r : rows) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      if (i) std::fputc(',', f.get());
      const Column& c = table[i];
      if (c.text) {
        std::fputs(c.text(r).c_str(), f.get());
      } else if (const double v = c.number(r); !std::isnan(v)) {
        std::fprintf(f.get(), "%.*f", c.decimals, v);
      }
    }
    std::fputc('\n', f.get());
  }
}

std::vector<TimeseriesColumn> timeseriesColumns(const model::ArmModel& arm, const std::vector<TimeseriesRow>& rows) {
  std::vector<TimeseriesColumn> out;
  for (const Column& c : columns(arm)) {
    TimeseriesColumn column;
    column.name = c.name;
    column.isText = static_cast<bool>(c.text);
    for (const TimeseriesRow& r : rows) {
      if (column.isText) column.texts.push_back(c.text(r));
      else column.numbers.push_back(c.number(r));
    }
    out.push_back(std::move(column));
  }
  return out;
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
    r.insertionForce = f.number(c++);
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
