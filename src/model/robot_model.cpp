#include "model/robot_model.hpp"

namespace panelsim::model {

const char* taskName(Task task) { return task == Task::Valve ? "valve" : "hotstab"; }

JointVector RobotModel::initialArmPosture(Task t) const {
  const auto& p = task(t).initialPosture;
  JointVector q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) q[i] = p[i];
  return q;
}

double RobotModel::initialJaw(Task t) const { return task(t).initialPosture[arm.dof()]; }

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
