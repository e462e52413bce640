#pragma once
// The constant world model: a WorldSpec compiled once (URDF parsed, meshes loaded, everything
// validated) and then shared read-only by every trial and thread.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/analytic_ik.hpp"
#include "model/arm_model.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

enum class Task { Valve, HotStab };
const char* taskName(Task task);  // "valve", "hotstab"

struct World {
  WorldSpec spec;
  ArmModel arm;
  std::optional<SlewPlanarIk> analyticIk;  // when the arm has the ARM5E shape
  TriangleMesh panelMesh, valveMesh, connectorMesh, socketMesh, vehicleMesh;
  std::vector<TriangleMesh> obstacleMeshes;  // one per spec.panel.obstacles entry, in its own frame

  const TaskSpec& task(Task t) const { return t == Task::Valve ? spec.tasks.valve : spec.tasks.hotstab; }
  // Poses as the world file states them (the truth at rest; the robot estimates its own).
  core::Pose wMb() const { return spec.vehicle.wMa * spec.arm.aMb; }
  core::Pose pMo(Task t) const { return t == Task::Valve ? spec.panel.valve.pMo : spec.panel.hotstab.pMo; }
  core::Pose bMo(Task t) const { return wMb().inverse() * spec.panel.wMp * pMo(t); }
  // A task waypoint in the arm base frame: the object frame moved along its z axis.
  core::Vec3 waypointInBase(Task t, double offset) const { return bMo(t) * core::Vec3(0.0, 0.0, offset); }
  JointVector initialArmPosture(Task t) const;  // the first dof() values of the initial posture
  double initialJaw(Task t) const;              // the value after them
};

// A world-parameter override applied before loading ("panel.valve.breakaway_torque" = "0.8"):
// how study factors reach a world, so the world's own checks apply to them.
using Override = std::pair<std::string, std::string>;

// Loads and validates a world file. Relative paths in it are relative to its folder; what it
// leaves out comes from defaultWorldSpec(dataDir). Bad input throws core::InputError located at
// the file, line and key path.
std::shared_ptr<const World> loadWorld(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                                       const std::vector<Override>& overrides = {});
// The same, from a spec already read (for tests and tools that build worlds in code).
std::shared_ptr<const World> compileWorld(WorldSpec spec);

// Reads a world file into a spec without loading the URDF or meshes.
WorldSpec readWorldSpec(const std::filesystem::path& file, const std::filesystem::path& dataDir,
                        const std::vector<Override>& overrides = {});

}  // namespace panelsim::model
