#pragma once
// A family of planning problems, as a YAML file under planners/families/ describes it (the format
// is in planners/README.md): which approach problems of which world, how the panel's pose varies,
// and what clutter is placed on the panel. problem_family.hpp samples problems from it.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/clutter.hpp"
#include "model/robot_model.hpp"

namespace panelsim::planning {

// One approach problem of the world: `waypoint` of `task` from the leg's start (legStart).
struct FamilyApproach {
  model::Task task = model::Task::Valve;
  std::string waypoint;
  std::string label;  // as the file writes it: "valve_pre_manipulation"
};

struct FamilySpec {
  std::string name;                            // "cage"
  std::filesystem::path source;                // the family file
  std::shared_ptr<const model::RobotModel> world;  // the world the problems are posed in, as drawn
  std::vector<FamilyApproach> approaches;      // one drawn per problem
  model::Range panelX, panelY, panelZ, panelYaw;  // panel offsets in its own frame: wMp · (x, y, z, yaw about z)
  std::vector<model::ClutterSpec> clutter;         // model/clutter.hpp
};

// The robot's model of a world file (planning may not load the truth: the caller, cli or a test,
// loads the world and hands over its robot model).
using RobotLoader = std::function<std::shared_ptr<const model::RobotModel>(const std::filesystem::path& worldFile)>;

// Reads a family file and loads its world with loadRobot (relative to the file; default
// worlds/tank.yaml under dataDir). Bad input (an unknown key or obstacle kind, a range written [hi, lo], a waypoint the
// task does not have, a window wider than its cage) throws core::InputError at file:line: key.
FamilySpec loadFamily(const std::filesystem::path& file, const std::filesystem::path& dataDir, const RobotLoader& loadRobot);

}  // namespace panelsim::planning
