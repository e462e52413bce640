#pragma once
// Generated clutter on the panel (issue 16): boxes, bars and protective cages, each made of
// rectangular blocks. A block becomes a panel obstacle of a copy of the world, exactly as a world
// file's panel.obstacles entry does (spec.panel.obstacles plus its mesh in obstacleMeshes), so the
// CollisionModel builds its FCL BVH and every scene, planner and check sees it as it sees
// worlds/tank_obstacle.yaml's bar.
//
// Simplifications (named in planners/README.md): a bar has a square section and no standoffs; a
// cage is four walls and a front plate with a square window, all plates of one thickness. Blocks
// of one piece of clutter touch face to face but never overlap, so each stays a closed mesh of its
// own for the scene's containment test.
#include <memory>
#include <string>
#include <vector>

#include "model/robot_model.hpp"

namespace panelsim::planning {

// A rectangular block centred on its frame: pMx on the panel, `size` along the frame's axes (m).
struct ClutterBlock {
  std::string name;
  core::Pose pMx = core::Pose::Identity();
  core::Vec3 size = core::Vec3::Zero();
};

// The closed, outward-facing mesh of a block of `size` centred on its frame (8 vertices, 12 triangles).
model::TriangleMesh blockMesh(const core::Vec3& size, const std::string& source);

// A protective cage around a device whose object frame is pMo (z along the approach, into the
// panel): a front plate across the approach `depth` in front of the object origin with a square
// window of side `opening` centred on the approach axis, and four walls from the plate to `back`
// behind the origin. `outer` is the plate's side, `wall` every plate's thickness. Needs
// opening + 2·wall ≤ outer. Eight blocks named name_top, name_bottom, name_left, name_right (the
// plate around the window) and name_wall_{left,right,top,bottom}.
std::vector<ClutterBlock> cageBlocks(const std::string& name, const core::Pose& pMo, double opening, double depth, double outer,
                                     double wall, double back);

// A copy of `world` with the panel at wMp and the blocks added to its panel obstacles. Throws
// core::InputError when a block's name is taken.
std::shared_ptr<const model::RobotModel> withClutter(const model::RobotModel& robot, const core::Pose& wMp,
                                                     const std::vector<ClutterBlock>& blocks);

}  // namespace panelsim::planning
