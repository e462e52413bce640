#include "model/collision_pairs.hpp"

#include <cmath>

#include "core/random.hpp"

namespace panelsim::model {
namespace {

bool hasGeometry(const ArmModel& arm, int link) { return !arm.links[link].collisions.empty(); }

// The nearest link with geometry above `link` along the chain, or -1.
int nearestGeometryAbove(const ArmModel& arm, int link) {
  for (int l = link; arm.links[l].parentJoint >= 0;) {
    l = arm.joints[arm.links[l].parentJoint].parentLink;
    if (hasGeometry(arm, l)) return l;
  }
  return -1;
}

}  // namespace

bool linkMoves(const ArmModel& arm, int link) {
  for (int j = arm.links[link].parentJoint; j >= 0; j = arm.links[arm.joints[j].parentLink].parentJoint) {
    if (arm.joints[j].type != JointType::Fixed) return true;
  }
  return false;
}

bool isJaw(const ArmModel& arm, int link) {
  const int j = arm.links[link].parentJoint;
  if (j < 0 || arm.gripperJoint < 0) return false;
  for (int k = j; k >= 0; k = arm.joints[k].mimicOf) {
    if (k == arm.gripperJoint) return true;
  }
  return false;
}

std::vector<LinkPair> selfCollisionCandidates(const ArmModel& arm) {
  std::vector<LinkPair> out;
  const int n = static_cast<int>(arm.links.size());
  for (int a = 0; a < n; ++a) {
    if (!hasGeometry(arm, a)) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!hasGeometry(arm, b)) continue;
      if (nearestGeometryAbove(arm, a) == b || nearestGeometryAbove(arm, b) == a) continue;  // neighbours
      if (!linkMoves(arm, a) && !linkMoves(arm, b)) continue;
      if (isJaw(arm, a) && isJaw(arm, b)) continue;
      out.push_back({b, a});
    }
  }
  return out;
}

std::vector<int> vehicleCollisionLinks(const ArmModel& arm) {
  std::vector<int> out;
  for (int l = 0; l < static_cast<int>(arm.links.size()); ++l) {
    if (hasGeometry(arm, l) && linkMoves(arm, l)) out.push_back(l);
  }
  return out;
}

std::vector<ArmSample> allowedCollisionSamples(const ArmModel& arm) {
  constexpr int kSamples = 256;
  core::RandomStream rng(1, "allowed collision matrix");
  std::vector<ArmSample> out;
  out.reserve(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    ArmSample s;
    s.q.resize(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) {
      const Joint& j = arm.armJoint(i);
      s.q[i] = std::isfinite(j.lower) && std::isfinite(j.upper) ? rng.uniform(j.lower, j.upper) : rng.uniform(-M_PI, M_PI);
    }
    s.jaw = arm.gripperJoint >= 0 ? rng.uniform(arm.joints[arm.gripperJoint].lower, arm.joints[arm.gripperJoint].upper) : 0.0;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace panelsim::model
