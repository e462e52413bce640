#include "planning/clutter.hpp"

#include <cassert>

#include "core/error.hpp"

namespace panelsim::planning {

model::TriangleMesh blockMesh(const core::Vec3& size, const std::string& source) {
  model::TriangleMesh mesh;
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

std::shared_ptr<const model::RobotModel> withClutter(const model::RobotModel& robot, const core::Pose& wMp,
                                                     const std::vector<ClutterBlock>& blocks) {
  auto out = std::make_shared<model::RobotModel>(robot);
  out->panel.wMp = wMp;
  for (const ClutterBlock& b : blocks) {
    for (const auto& o : out->panel.obstacles)
      if (o.name == b.name) throw core::InputError("clutter block '" + b.name + "': the name is taken by another obstacle");
    model::ObstacleSpec o;
    o.name = b.name;
    o.pMx = b.pMx;
    out->panel.obstacles.push_back(o);
    out->obstacleMeshes.push_back(blockMesh(b.size, "generated block " + b.name));
  }
  return out;
}

}  // namespace panelsim::planning
