#pragma once
// Generated clutter on the panel (issue 16): boxes, bars and protective cages, each made of
// rectangular blocks, as the `clutter:` list of a family file under planners/families/ describes
// them (format: planners/README.md). Geometry only: a block becomes a panel obstacle of a world,
// exactly as a world file's panel.obstacles entry does. Two users draw from one generator:
// `panelsim bench-planners --family` (planning/problem_family.hpp) and a world's `panel.clutter`
// key (worlds/README.md), which the loader expands into panel.obstacles, so the physics, the
// referee, the planner and `panelsim check` all meet the same blocks.
//
// Simplifications (named in planners/README.md): a bar has a square section and no standoffs; a
// cage is four walls and a front plate with a square window, all plates of one thickness. Blocks
// of one piece of clutter touch face to face but never overlap, so each stays a closed mesh of its
// own for the planner's containment test.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "core/yaml.hpp"
#include "model/mesh.hpp"
#include "model/robot_model.hpp"  // Task
#include "model/world_spec.hpp"

namespace panelsim::model {

// A number drawn uniformly from [lo, hi]; lo == hi is a fixed value.
struct Range {
  double lo = 0.0, hi = 0.0;
  double sample(core::RandomStream& rng) const { return lo == hi ? lo : rng.uniform(lo, hi); }
  bool varies() const { return lo != hi; }
};

// A number, or [lo, hi] with lo ≤ hi, at `key` of `m` (absent: `out` unchanged).
void readRange(core::YamlMap& m, const std::string& key, Range& out, core::Bound bound = core::Bound::any());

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
  Task around = Task::Valve;     // cage: the device it protects
  Range opening{0.12, 0.12};     // cage: side of the square window
  Range cageDepth{0.12, 0.12};   // cage: the plate's distance in front of the object origin
  double outer = 0.3, wall = 0.01, back = 0.05;  // cage: plate side, thickness, walls' reach behind the origin
};

// The `clutter:` list of a family file (absent: none). Bad input (an unknown key or kind, a range
// written [hi, lo], a window wider than its cage, two entries of one name) throws core::InputError
// at file:line: key.
std::vector<ClutterSpec> readClutterList(core::YamlMap& m);

// A rectangular block centred on its frame: pMx on the panel, `size` along the frame's axes (m).
struct ClutterBlock {
  std::string name;
  core::Pose pMx = core::Pose::Identity();
  core::Vec3 size = core::Vec3::Zero();
};

// The closed, outward-facing mesh of a block of `size` centred on its frame (8 vertices, 12 triangles).
TriangleMesh blockMesh(const core::Vec3& size, const std::string& source);

// A protective cage around a device whose object frame is pMo (z along the approach, into the
// panel): a front plate across the approach `depth` in front of the object origin with a square
// window of side `opening` centred on the approach axis, and four walls from the plate to `back`
// behind the origin. `outer` is the plate's side, `wall` every plate's thickness. Needs
// opening + 2·wall ≤ outer. Eight blocks named name_top, name_bottom, name_left, name_right (the
// plate around the window) and name_wall_{left,right,top,bottom}.
std::vector<ClutterBlock> cageBlocks(const std::string& name, const core::Pose& pMo, double opening, double depth, double outer,
                                     double wall, double back);

// What a draw sampled, by name ("bar_0.x", "cage.opening", "box.count"): only what varies.
using ClutterParameters = std::vector<std::pair<std::string, double>>;

// The blocks of one clutter entry, drawn from `rng` (a cage sits around the device whose object
// frame on the panel pMo gives); what was sampled goes to `record`, and a cage's window to
// `opening` when it is still empty.
std::vector<ClutterBlock> placeClutter(const ClutterSpec& c, const std::function<core::Pose(Task)>& pMo, core::RandomStream& rng,
                                       ClutterParameters& record, std::optional<double>& opening);

// A block as a panel obstacle (ObstacleSpec::block set, no mesh file).
ObstacleSpec blockObstacle(const ClutterBlock& b);

}  // namespace panelsim::model
