#pragma once
// The robot's own model of its arm and of the scene: what it believes, built from the world
// file's nominal scene (the panel and its devices as drawn, the markers where the drawing puts
// them, the camera as calibrated, the arm as its URDF says) and never from the truth
// (../shared/DESIGN.md, "Two worlds from one file"). Control, mission and planning get this type
// and nothing else of the world: tests/layer_rules.cmake forbids them model/world.hpp,
// model/deviations.hpp and model/true_state.hpp. Compiled once with the truth (model::loadWorld),
// then shared read-only by every trial and thread.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/analytic_ik.hpp"
#include "model/arm_model.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

enum class Task { Valve, HotStab };
const char* taskName(Task task);  // "valve", "hotstab"

// The panel as drawn: where it stands and where its devices and obstacles sit on it.
struct PanelModel {
  core::Pose wMp = core::Pose::Identity();  // the panel in the world, the vehicle at rest
  core::Pose pMv = core::Pose::Identity();  // the valve's object frame (its pMo)
  core::Pose pMh = core::Pose::Identity();  // the hot-stab's object frame (its pMo, seated)
  double valveRange = 0.0;                  // rad from closed to open, as its datasheet says
  std::vector<ObstacleSpec> obstacles;
};

struct RobotModel {
  std::string name;
  std::filesystem::path source;  // the world file, for messages ("" for a world built in code)
  ArmModel arm;                  // the URDF as designed
  std::optional<SlewPlanarIk> analyticIk;  // when the arm has the ARM5E shape
  core::Pose wMa = core::Pose::Identity();  // the vehicle at rest, where the world file puts it
  core::Pose aMb = core::Pose::Identity();  // the arm's mount on the vehicle, as designed
  PanelModel panel;
  TriangleMesh panelMesh, valveMesh, connectorMesh, socketMesh, vehicleMesh;
  std::vector<TriangleMesh> obstacleMeshes;  // one per panel.obstacles entry, in its own frame
  std::vector<CameraSpec> cameras;  // as calibrated: intrinsics, distortion and mount
  std::vector<MarkerSpec> markers;  // as drawn: placements and sizes
  ControllerSpec controller;        // the robot's tuning
  TasksSpec tasks;

  const TaskSpec& task(Task t) const { return t == Task::Valve ? tasks.valve : tasks.hotstab; }
  core::Pose pMo(Task t) const { return t == Task::Valve ? panel.pMv : panel.pMh; }
  core::Pose wMb() const { return wMa * aMb; }
  // The device as drawn, seen from the arm base with the vehicle at rest.
  core::Pose bMo(Task t) const { return wMb().inverse() * panel.wMp * pMo(t); }
  // A task waypoint in the arm base frame: the drawn object frame moved along its z axis.
  core::Vec3 waypointInBase(Task t, double offset) const { return bMo(t) * core::Vec3(0.0, 0.0, offset); }
  // A world for another arm than the built-in ARM5E need not give the task postures: the two
  // below then throw core::InputError naming the key the world must give (exit 2 for a command).
  bool hasInitialPosture(Task t) const { return !task(t).initialPosture.empty(); }
  JointVector initialArmPosture(Task t) const;  // the first dof() values of the initial posture
  double initialJaw(Task t) const;              // the value after them
  // The jaw for what has no task: the valve task's initial jaw when given, else 0 (closed) moved
  // inside the gripper joint's limits.
  double restJaw() const;
  const MarkerSpec* marker(const std::string& name) const;  // null when there is none
};

// The robot's model of the nominal scene `spec` with its arm `arm` (loaded from spec.arm.urdf)
// and the scene's meshes, in the order of RobotModel's fields.
struct SceneMeshes {
  TriangleMesh panel, valve, connector, socket, vehicle;
  std::vector<TriangleMesh> obstacles;
};
RobotModel makeRobotModel(const WorldSpec& spec, ArmModel arm, SceneMeshes meshes);

}  // namespace panelsim::model
