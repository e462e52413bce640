#include "model/clutter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace panelsim::model {
namespace {

using core::Bound;
using core::YamlMap;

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
      e.readChoice<Task>("around", c.around, {{"valve", Task::Valve}, {"hotstab", Task::HotStab}});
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

int sampleCount(const Range& r, core::RandomStream& rng) {
  if (!r.varies()) return static_cast<int>(r.lo);
  return static_cast<int>(r.lo) + std::min(static_cast<int>(rng.uniform() * (r.hi - r.lo + 1.0)), static_cast<int>(r.hi - r.lo));
}

}  // namespace

void readRange(YamlMap& m, const std::string& key, Range& out, Bound bound) {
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

std::vector<ClutterSpec> readClutterList(YamlMap& m) {
  std::vector<ClutterSpec> out;
  const YAML::Node clutter = m.take("clutter");
  if (clutter && !clutter.IsSequence()) throw m.error("clutter", "expected a list");
  for (std::size_t i = 0; clutter && i < clutter.size(); ++i) {
    const std::string path = m.keyPath("clutter") + "." + std::to_string(i);
    if (!clutter[i].IsMap()) throw core::InputError({m.file(), clutter[i].Mark().line + 1}, path, "expected a mapping of keys to values");
    YamlMap entry(clutter[i], m.file(), path);
    out.push_back(readClutter(entry));
    entry.finish();
    for (std::size_t j = 0; j + 1 < out.size(); ++j)
      if (out[j].name == out.back().name) throw entry.error("name", "'" + out.back().name + "' names an earlier entry too");
  }
  return out;
}

TriangleMesh blockMesh(const core::Vec3& size, const std::string& source) {
  TriangleMesh mesh;
  mesh.source = source;
  const core::Vec3 h = 0.5 * size;
  // Vertex i has +x when bit 0 is set, +y for bit 1, +z for bit 2.
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};
  return mesh;
}

std::vector<ClutterBlock> cageBlocks(const std::string& name, const core::Pose& pMo, double opening, double depth, double outer,
                                     double wall, double back) {
  assert(opening + 2.0 * wall <= outer);
  const double s = 0.5 * outer, w = 0.5 * opening;
  // A block by its extent [lo, hi] along each axis of the object frame.
  const auto block = [&](const std::string& part, const core::Vec3& lo, const core::Vec3& hi) {
    return ClutterBlock{name + "_" + part, pMo * core::makePose(0.5 * (lo + hi), core::Vec3::Zero()), hi - lo};
  };
  const double z0 = -depth - wall, z1 = -depth;  // the front plate, facing the arm
  return {block("top", {-s, w, z0}, {s, s, z1}),
          block("bottom", {-s, -s, z0}, {s, -w, z1}),
          block("left", {-s, -w, z0}, {-w, w, z1}),
          block("right", {w, -w, z0}, {s, w, z1}),
          block("wall_left", {-s, -s, z1}, {-s + wall, s, back}),
          block("wall_right", {s - wall, -s, z1}, {s, s, back}),
          block("wall_top", {-s + wall, s - wall, z1}, {s - wall, s, back}),
          block("wall_bottom", {-s + wall, -s, z1}, {s - wall, -s + wall, back})};
}

std::vector<ClutterBlock> placeClutter(const ClutterSpec& c, const std::function<core::Pose(Task)>& pMo, core::RandomStream& rng,
                                       ClutterParameters& record, std::optional<double>& opening) {
  // A parameter's value, recorded only when the family lets it vary.
  const auto draw = [&](const std::string& name, const Range& r) {
    const double x = r.sample(rng);
    if (r.varies()) record.emplace_back(name, x);
    return x;
  };
  if (c.kind == ClutterKind::Cage) {
    const double w = draw(c.name + ".opening", c.opening);
    const double d = draw(c.name + ".depth", c.cageDepth);
    if (!opening) opening = w;
    return cageBlocks(c.name, pMo(c.around), w, d, c.outer, c.wall, c.back);
  }
  std::vector<ClutterBlock> blocks;
  const int n = sampleCount(c.count, rng);
  if (c.count.varies()) record.emplace_back(c.name + ".count", n);
  for (int i = 0; i < n; ++i) {
    const std::string name = c.name + "_" + std::to_string(i);
    const std::string key = n > 1 ? name : c.name;
    const double x = draw(key + ".x", c.x), y = draw(key + ".y", c.y);
    if (c.kind == ClutterKind::Box) {
      const core::Vec3 size(draw(key + ".width", c.width), draw(key + ".height", c.height), draw(key + ".depth", c.depth));
      const double yaw = draw(key + ".yaw", c.yaw);
      blocks.push_back({name, core::makePose({x, y, 0.5 * size.z()}, {0.0, 0.0, yaw}), size});  // standing on the face
    } else {
      const double length = draw(key + ".length", c.length), t = draw(key + ".thickness", c.thickness);
      const double standoff = draw(key + ".standoff", c.standoff), angle = draw(key + ".angle", c.angle);
      blocks.push_back({name, core::makePose({x, y, standoff}, {0.0, 0.0, angle}), {length, t, t}});
    }
  }
  return blocks;
}

ObstacleSpec blockObstacle(const ClutterBlock& b) {
  ObstacleSpec o;
  o.name = b.name;
  o.pMx = b.pMx;
  o.block = b.size;
  return o;
}

}  // namespace panelsim::model
