#include "planning/motion.hpp"

#include <algorithm>
#include <cmath>

namespace panelsim::planning {

ArmState interpolate(const ArmState& a, const ArmState& b, double fraction) {
  return {a.q + fraction * (b.q - a.q), a.jaw + fraction * (b.jaw - a.jaw)};
}

double bodyDisplacement(const ArmBody& body, const ArmState& a, const ArmState& b) {
  const int dof = static_cast<int>(a.q.size());
  double d = 0.0;
  for (int i = 0; i < dof; ++i) d += body.reach[i] * std::abs(b.q[i] - a.q[i]);
  return d + body.reach[dof] * std::abs(b.jaw - a.jaw);
}

double maxDisplacement(const CollisionModel& model, const ArmState& a, const ArmState& b) {
  double d = 0.0;
  for (const auto& body : model.armBodies()) d = std::max(d, bodyDisplacement(body, a, b));
  return d;
}

int stepsFor(const CollisionModel& model, const ArmState& a, const ArmState& b, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(maxDisplacement(model, a, b) / resolution)));
}

std::optional<MotionContact> firstContactDiscrete(const Scene& scene, const ArmState& a, const ArmState& b, double resolution) {
  const int n = stepsFor(scene.model(), a, b, resolution);
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    const ArmState s = interpolate(a, b, f);
    if (scene.isFree(s.q, s.jaw)) continue;
    if (auto c = scene.deepestContact(s.q, s.jaw)) return MotionContact{f, *c};
  }
  return std::nullopt;
}

namespace {

// Below this box distance the exact mesh distance is worth its cost; above it the box distance
// (a lower bound) already allows long steps.
constexpr double kExactBelow = 0.02;

// Conservative advancement of one pair over [0, limit]: the first fraction where it touches.
std::optional<double> pairFirstContact(const Scene& scene, const BodyPair& p, const ArmState& a, const ArmState& b, double limit,
                                       const ContinuousOptions& options) {
  const auto& bodies = scene.model().armBodies();
  double speed = bodyDisplacement(bodies[p.arm], a, b);  // m per unit fraction, bound
  if (p.self) speed += bodyDisplacement(bodies[p.other], a, b);
  double t = 0.0;
  ArmPoses poses;
  for (int it = 0; it < options.maxIterations; ++it) {
    const ArmState s = interpolate(a, b, t);
    scene.armPoses(s.q, s.jaw, poses);
    double d = scene.pairBoxDistance(poses, p);
    if (d < kExactBelow) d = scene.pairDistance(poses, p);
    if (d <= options.tolerance) return t;
    if (speed <= 0.0) return std::nullopt;  // the pair does not move relative to itself
    if (t >= limit) return std::nullopt;
    // Step so that the gap cannot close below the tolerance before the next evaluation.
    t = std::min(limit, t + (d - 0.5 * options.tolerance) / speed);
  }
  return t;  // never silently free
}

}  // namespace

std::optional<MotionContact> firstContactContinuous(const Scene& scene, const ArmState& a, const ArmState& b,
                                                    const ContinuousOptions& options) {
  std::optional<MotionContact> first;
  for (const BodyPair& p : scene.pairs()) {
    const double limit = first ? first->fraction : 1.0;
    const auto t = pairFirstContact(scene, p, a, b, limit, options);
    if (!t || (first && *t >= first->fraction)) continue;
    const ArmState s = interpolate(a, b, *t);
    Contact c{p, scene.model().pairName(p), 0.0};
    if (auto deepest = scene.deepestContact(s.q, s.jaw)) c.depth = deepest->depth;
    first = MotionContact{*t, c};
  }
  return first;
}

std::optional<PathContact> verifyPath(const Scene& scene, const std::vector<ArmState>& path, double resolution) {
  if (path.empty()) return std::nullopt;
  if (auto c = scene.deepestContact(path.front().q, path.front().jaw)) return PathContact{-1, 0.0, *c, false};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (auto c = firstContactDiscrete(scene, path[i], path[i + 1], resolution)) return PathContact{static_cast<int>(i), c->fraction, c->contact, false};
    if (auto c = firstContactContinuous(scene, path[i], path[i + 1])) return PathContact{static_cast<int>(i), c->fraction, c->contact, true};
  }
  return std::nullopt;
}

}  // namespace panelsim::planning
