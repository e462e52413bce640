#include "planning/family_spec.hpp"

#include <cmath>

#include "core/yaml.hpp"

namespace panelsim::planning {
namespace {

using core::Bound;
using core::YamlMap;

// A number, or [lo, hi] with lo ≤ hi.
void readRange(YamlMap& m, const std::string& key, Range& out, Bound bound = Bound::any()) {
  if (!m.has(key)) return;
  if (m.node()[key].IsSequence()) {
    std::vector<double> v;
    m.read(key, v, bound);
    if (v.size() != 2) throw m.error(key, "expected a number or [lo, hi]");
    if (v[0] > v[1]) throw m.error(key, "lo must not exceed hi");
    out = {v[0], v[1]};
  } else {
    double x = 0.0;
    m.read(key, x, bound);
    out = {x, x};
  }
}

void readCount(YamlMap& m, Range& out) {
  readRange(m, "count", out, Bound::range(0.0, 100.0));
  if (out.lo != std::floor(out.lo) || out.hi != std::floor(out.hi)) throw m.error("count", "expected whole numbers");
}

ClutterSpec readClutter(YamlMap& e) {
  ClutterSpec c;
  e.require("kind");
  e.readChoice<ClutterKind>("kind", c.kind, {{"box", ClutterKind::Box}, {"bar", ClutterKind::Bar}, {"cage", ClutterKind::Cage}});
  c.name = c.kind == ClutterKind::Box ? "box" : c.kind == ClutterKind::Bar ? "bar" : "cage";
  e.read("name", c.name);
  const Bound positive = Bound::positive();
  if (c.kind != ClutterKind::Cage) {  // boxes and bars: how many, and where on the face
    readCount(e, c.count);
    readRange(e, "x", c.x);
    readRange(e, "y", c.y);
  }
  switch (c.kind) {
    case ClutterKind::Box:
      readRange(e, "width", c.width, positive);
      readRange(e, "height", c.height, positive);
      readRange(e, "depth", c.depth, positive);
      readRange(e, "yaw", c.yaw);
      break;
    case ClutterKind::Bar:
      readRange(e, "length", c.length, positive);
      readRange(e, "thickness", c.thickness, positive);
      readRange(e, "standoff", c.standoff, Bound::nonNegative());
      readRange(e, "angle", c.angle);
      break;
    case ClutterKind::Cage:
      e.readChoice<model::Task>("around", c.around, {{"valve", model::Task::Valve}, {"hotstab", model::Task::HotStab}});
      readRange(e, "opening", c.opening, positive);
      readRange(e, "depth", c.cageDepth, positive);
      e.read("size", c.outer, positive);
      e.read("wall", c.wall, positive);
      e.read("back", c.back, Bound::any());
      if (c.opening.hi + 2.0 * c.wall > c.outer) throw e.error("opening", "the window (plus two walls) must fit in the cage's size");
      if (c.back <= -c.cageDepth.hi) throw e.error("back", "the walls must reach behind the front plate (back > -depth)");
      break;
  }
  return c;
}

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

  const YAML::Node clutter = m.take("clutter");
  if (clutter && !clutter.IsSequence()) throw m.error("clutter", "expected a list");
  for (std::size_t i = 0; clutter && i < clutter.size(); ++i) {
    const std::string path = m.keyPath("clutter") + "." + std::to_string(i);
    if (!clutter[i].IsMap()) throw core::InputError({m.file(), clutter[i].Mark().line + 1}, path, "expected a mapping of keys to values");
    YamlMap entry(clutter[i], m.file(), path);
    f.clutter.push_back(readClutter(entry));
    entry.finish();
    for (std::size_t j = 0; j + 1 < f.clutter.size(); ++j)
      if (f.clutter[j].name == f.clutter.back().name) throw entry.error("name", "'" + f.clutter.back().name + "' names an earlier entry too");
  }
  m.finish();
  return f;
}

}  // namespace panelsim::planning
