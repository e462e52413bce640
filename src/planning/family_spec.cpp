#include "planning/family_spec.hpp"

#include "core/yaml.hpp"

namespace panelsim::planning {
namespace {

using core::YamlMap;
using model::readRange;

FamilyApproach readApproach(const YamlMap& m, const std::string& key, const std::string& label, const model::RobotModel& world) {
  FamilyApproach a;
  a.label = label;
  const auto split = label.find('_');
  const std::string task = label.substr(0, split);
  if (split == std::string::npos || (task != "valve" && task != "hotstab"))
    throw m.error(key, "'" + label + "' is not TASK_WAYPOINT with TASK valve or hotstab (e.g. valve_pre_manipulation)");
  a.task = task == "valve" ? model::Task::Valve : model::Task::HotStab;
  a.waypoint = label.substr(split + 1);
  std::string names;
  for (const auto& w : world.task(a.task).waypoints) {
    if (w.name == a.waypoint) return a;
    names += (names.empty() ? "" : ", ") + w.name;
  }
  throw m.error(key, "task " + task + " has no waypoint '" + a.waypoint + "' (it has: " + names + ")");
}

}  // namespace

FamilySpec loadFamily(const std::filesystem::path& file, const std::filesystem::path& dataDir, const RobotLoader& loadRobot) {
  YamlMap m = YamlMap::loadFile(file);
  FamilySpec f;
  f.source = file;
  m.require("name");
  m.read("name", f.name);
  if (f.name.empty() || f.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw m.error("name", "expected lower-case letters, digits and _ (it names the output files)");
  std::filesystem::path world = dataDir / "worlds" / "tank.yaml";
  m.readPath("world", world);
  f.world = loadRobot(world);

  m.require("problems");
  const YAML::Node problems = m.take("problems");
  if (!problems.IsSequence() || problems.size() == 0) throw m.error("problems", "expected a list of approach problems");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (!problems[i].IsScalar()) throw m.error("problems", "expected words such as valve_pre_manipulation");
    f.approaches.push_back(readApproach(m, "problems", problems[i].Scalar(), *f.world));
  }

  YamlMap pose = m.map("panel_pose");
  readRange(pose, "x", f.panelX);
  readRange(pose, "y", f.panelY);
  readRange(pose, "z", f.panelZ);
  readRange(pose, "yaw", f.panelYaw);
  pose.finish();

  f.clutter = model::readClutterList(m);
  m.finish();
  return f;
}

}  // namespace panelsim::planning
