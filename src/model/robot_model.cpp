#include "model/robot_model.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "model/arm_defaults.hpp"

namespace panelsim::model {

const char* taskName(Task task) { return task == Task::Valve ? "valve" : "hotstab"; }

namespace {

void requirePosture(const RobotModel& robot, Task t) {
  if (robot.hasInitialPosture(t)) return;
  const ArmModel& arm = robot.arm;
  const std::string count = std::to_string(arm.dof() + (arm.gripperJoint >= 0 ? 1 : 0));
  throw core::InputError({robot.source.string(), 0}, std::string("tasks.") + taskName(t) + ".initial_posture",
                         std::string("missing: this command needs the ") + taskName(t) + " task's initial posture, which a world for this arm must give (" +
                             count + " numbers: the " + jointCountSource(arm) + (arm.gripperJoint >= 0 ? ", then the jaw" : "") + ")");
}

}  // namespace

JointVector RobotModel::initialArmPosture(Task t) const {
  requirePosture(*this, t);
  const auto& p = task(t).initialPosture;
  JointVector q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) q[i] = p[i];
  return q;
}

double RobotModel::initialJaw(Task t) const {
  requirePosture(*this, t);
  const auto& p = task(t).initialPosture;
  return static_cast<int>(p.size()) > arm.dof() ? p[arm.dof()] : 0.0;
}

double RobotModel::restJaw() const {
  if (hasInitialPosture(Task::Valve)) return initialJaw(Task::Valve);
  if (arm.gripperJoint < 0) return 0.0;
  const Joint& jaw = arm.joints[arm.gripperJoint];
  return std::clamp(0.0, jaw.lower, jaw.upper);
}

const MarkerSpec* RobotModel::marker(const std::string& name) const {
  for (const auto& m : markers)
    if (m.name == name) return &m;
  return nullptr;
}

RobotModel makeRobotModel(const WorldSpec& spec, ArmModel arm, SceneMeshes meshes) {
  RobotModel r;
  r.name = spec.name;
  r.source = spec.source;
  r.analyticIk = SlewPlanarIk::fromModel(arm);
  r.arm = std::move(arm);
  r.wMa = spec.vehicle.wMa;
  r.aMb = spec.arm.aMb;
  r.panel.wMp = spec.panel.wMp;
  r.panel.pMv = spec.panel.valve.pMo;
  r.panel.pMh = spec.panel.hotstab.pMo;
  r.panel.valveRange = spec.panel.valve.range;
  r.panel.obstacles = spec.panel.obstacles;
  r.panelMesh = std::move(meshes.panel);
  r.valveMesh = std::move(meshes.valve);
  r.connectorMesh = std::move(meshes.connector);
  r.socketMesh = std::move(meshes.socket);
  r.vehicleMesh = std::move(meshes.vehicle);
  r.obstacleMeshes = std::move(meshes.obstacles);
  r.cameras = spec.cameras;
  r.markers = spec.markers;
  r.controller = spec.controller;
  r.tasks = spec.tasks;
  return r;
}

}  // namespace panelsim::model
