#pragma once
// The truth of a world: its file's nominal scene with the file's deviations applied (the panel as
// installed, the markers as glued, the camera as it really images, the arm as built), compiled
// once (URDF parsed, meshes loaded, everything validated) and then shared read-only by every trial
// and thread. Physics, sensing and the referee use it. The robot's own model, compiled from the
// same file's nominal scene, comes with it in `robot`, for the trial harness to hand to the robot:
// control, mission and planning may not include this header (tests/layer_rules.cmake).
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/deviations.hpp"
#include "model/robot_model.hpp"
#include "model/true_state.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

struct World {
  WorldSpec spec;            // the true scene: the file's nominal one with `deviations` applied
  DeviationSpec deviations;  // how the truth differs from the file's nominal scene (already applied)
  ArmModel arm;              // as built
  TriangleMesh panelMesh, valveMesh, connectorMesh, socketMesh, vehicleMesh;
  std::vector<TriangleMesh> obstacleMeshes;  // one per spec.panel.obstacles entry, in its own frame
  std::shared_ptr<const RobotModel> robot;   // what the robot believes: the file's nominal scene

  const TaskSpec& task(Task t) const { return t == Task::Valve ? spec.tasks.valve : spec.tasks.hotstab; }
  // True poses at rest (the robot estimates its own).
  core::Pose wMb() const { return spec.vehicle.wMa * spec.arm.aMb; }
  core::Pose pMo(Task t) const { return t == Task::Valve ? spec.panel.valve.pMo : spec.panel.hotstab.pMo; }
  core::Pose bMo(Task t) const { return wMb().inverse() * spec.panel.wMp * pMo(t); }
  // A task waypoint in the arm base frame: the true object frame moved along its z axis.
  core::Vec3 waypointInBase(Task t, double offset) const { return bMo(t) * core::Vec3(0.0, 0.0, offset); }
  // The task's initial posture (the same joint values on the arm as built as on the robot's model).
  JointVector initialArmPosture(Task t) const { return robot->initialArmPosture(t); }
  double initialJaw(Task t) const { return robot->initialJaw(t); }
};

// A world-parameter override applied before loading ("panel.valve.breakaway_torque" = "0.8"):
// how study factors reach a world, so the world's own checks apply to them.
using Override = std::pair<std::string, std::string>;

// What a world file says: its nominal scene and its deviations section.
struct WorldFile {
  WorldSpec nominal;
  DeviationSpec deviations;
};

class LoadCache;

// Loads and validates a world file. Relative paths in it are relative to its folder; what it
// leaves out comes from defaultWorldSpec(dataDir). Bad input throws core::InputError located at
// the file, line and key path. With `files`, the URDF and meshes come from it when it holds them
// and go into it when it does not (model/load_cache.hpp: how the study runner parses them once).
std::shared_ptr<const World> loadWorld(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                                       const std::vector<Override>& overrides = {}, LoadCache* files = nullptr);
// The same, from a spec already read (for tests and tools that build worlds in code).
std::shared_ptr<const World> compileWorld(WorldSpec nominal, DeviationSpec deviations = {});

// Reads a world file without loading the URDF or meshes.
WorldFile readWorldFile(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                        const std::vector<Override>& overrides = {});

}  // namespace panelsim::model
