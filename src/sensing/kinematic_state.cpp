#include "sensing/kinematic_state.hpp"

#include "model/kinematics.hpp"

namespace panelsim::sensing {

model::TrueState kinematicState(const model::World& world, const model::JointVector& q, double jaw, const core::Pose& wMa,
                                double time) {
  model::TrueState s;
  s.time = time;
  s.wMa = wMa;
  const int n = world.arm.dof();
  s.q = q;
  s.qdot = model::JointVector::Zero(n);
  s.torque = model::JointVector::Zero(n);
  s.jaw = jaw;
  std::vector<core::Pose> bMl;
  model::linkPoses(world.arm, q, jaw, bMl);
  const core::Pose wMb = wMa * world.spec.arm.aMb;
  for (const auto& M : bMl) s.wMl.push_back(wMb * M);
  s.wMp = world.spec.panel.wMp;
  s.valveAngle = world.spec.panel.valve.initialAngle;
  s.wMh = world.spec.panel.wMp * world.spec.panel.hotstab.pMo;
  s.connectorDepth = world.spec.panel.hotstab.insertionLength;
  return s;
}

model::TrueState kinematicState(const model::World& world, const model::JointVector& q, double jaw) {
  return kinematicState(world, q, jaw, world.spec.vehicle.wMa);
}

}  // namespace panelsim::sensing
