#pragma once
// The arm's reach envelope, sampled on a regular grid over the joint limits.
#include "model/arm_model.hpp"

namespace panelsim::model {

struct ReachEnvelope {
  int gridPerJoint = 0;
  double minRadius = 0.0;  // m, tip distance from the base origin
  double maxRadius = 0.0;
  Eigen::AlignedBox3d box; // of the tip positions, base frame
};

// Joints without finite limits are sampled over one turn.
ReachEnvelope reachEnvelope(const ArmModel& model, int gridPerJoint);

}  // namespace panelsim::model
