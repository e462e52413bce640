#include "model/reach.hpp"

#include <cmath>

#include "model/kinematics.hpp"

namespace panelsim::model {

ReachEnvelope reachEnvelope(const ArmModel& model, int gridPerJoint) {
  ReachEnvelope r;
  r.gridPerJoint = gridPerJoint;
  r.minRadius = INFINITY;
  const int n = model.dof();
  std::vector<int> index(n, 0);
  JointVector q(n);
  while (true) {
    for (int i = 0; i < n; ++i) {
      const Joint& j = model.armJoint(i);
      const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
      const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
      q[i] = lo + (hi - lo) * index[i] / (gridPerJoint - 1);
    }
    const core::Vec3 p = tipPose(model, q).translation();
    r.box.extend(p);
    r.minRadius = std::min(r.minRadius, p.norm());
    r.maxRadius = std::max(r.maxRadius, p.norm());
    int k = 0;
    while (k < n && ++index[k] == gridPerJoint) index[k++] = 0;
    if (k == n) break;
  }
  return r;
}

}  // namespace panelsim::model
