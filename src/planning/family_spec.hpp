#pragma once
// A family of planning problems, as a YAML file under planners/families/ describes it (the format
// is in planners/README.md): which approach problems of which world, how the panel's pose varies,
// and what clutter is placed on the panel. problem_family.hpp samples problems from it.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "model/robot_model.hpp"

namespace panelsim::planning {

// A number drawn uniformly from [lo, hi]; lo == hi is a fixed value.
struct Range {
  double lo = 0.0, hi = 0.0;
  double sample(core::RandomStream& rng) const { return lo == hi ? lo : rng.uniform(lo, hi); }
  bool varies() const { return lo != hi; }
};

// One approach problem of the world: `waypoint` of `task` from the leg's start (legStart).
struct FamilyApproach {
  model::Task task = model::Task::Valve;
  std::string waypoint;
  std::string label;  // as the file writes it: "valve_pre_manipulation"
};

enum class ClutterKind { Box, Bar, Cage };

// One entry of `clutter:`. Lengths in metres, angles in radians, positions in the panel frame
// (x right, y up, z out of the face toward the vehicle; origin at the centre of the face).
struct ClutterSpec {
  ClutterKind kind = ClutterKind::Box;
  std::string name;              // prefix of the blocks' names; default: the kind
  Range count{1.0, 1.0};         // box, bar: how many (integers)
  Range x, y;                    // box, bar: the centre on the face
  Range width{0.05, 0.05}, height{0.05, 0.05}, depth{0.05, 0.05};  // box: along panel x, y, z
  Range yaw;                     // box: about the panel normal
  Range length{0.3, 0.3}, thickness{0.03, 0.03}, standoff{0.15, 0.15}, angle;  // bar
  model::Task around = model::Task::Valve;  // cage: the device it protects
  Range opening{0.12, 0.12};     // cage: side of the square window
  Range cageDepth{0.12, 0.12};   // cage: the plate's distance in front of the object origin
  double outer = 0.3, wall = 0.01, back = 0.05;  // cage: plate side, thickness, walls' reach behind the origin
};

struct FamilySpec {
  std::string name;                            // "cage"
  std::filesystem::path source;                // the family file
  std::shared_ptr<const model::RobotModel> world;  // the world the problems are posed in, as drawn
  std::vector<FamilyApproach> approaches;      // one drawn per problem
  Range panelX, panelY, panelZ, panelYaw;      // panel offsets in its own frame: wMp · (x, y, z, yaw about z)
  std::vector<ClutterSpec> clutter;
};

// The robot's model of a world file (planning may not load the truth: the caller, cli or a test,
// loads the world and hands over its robot model).
using RobotLoader = std::function<std::shared_ptr<const model::RobotModel>(const std::filesystem::path& worldFile)>;

// Reads a family file and loads its world with loadRobot (relative to the file; default
// worlds/tank.yaml under dataDir). Bad input (an unknown key or obstacle kind, a range written [hi, lo], a waypoint the
// task does not have, a window wider than its cage) throws core::InputError at file:line: key.
FamilySpec loadFamily(const std::filesystem::path& file, const std::filesystem::path& dataDir, const RobotLoader& loadRobot);

}  // namespace panelsim::planning
