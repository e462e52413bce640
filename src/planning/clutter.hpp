#pragma once
// Generated clutter (model/clutter.hpp) in the planner's collision world: a block becomes a panel
// obstacle of a copy of the world, exactly as a world file's panel.obstacles entry does
// (spec.panel.obstacles plus its mesh in obstacleMeshes), so the CollisionModel builds its FCL BVH
// and every scene, planner and check sees it as it sees worlds/tank_obstacle.yaml's bar.
#include <memory>
#include <vector>

#include "model/clutter.hpp"
#include "model/robot_model.hpp"

namespace panelsim::planning {

// A copy of `world` with the panel at wMp and the blocks added to its panel obstacles. Throws
// core::InputError when a block's name is taken.
std::shared_ptr<const model::RobotModel> withClutter(const model::RobotModel& robot, const core::Pose& wMp,
                                                     const std::vector<model::ClutterBlock>& blocks);

}  // namespace panelsim::planning
