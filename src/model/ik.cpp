#include "model/ik.hpp"

#include <cmath>

#include "model/analytic_ik.hpp"
#include "model/kinematics.hpp"

namespace panelsim::model {
namespace {

JointVector clampToLimits(const ArmModel& model, JointVector q) {
  for (int i = 0; i < model.dof(); ++i) q[i] = std::clamp(q[i], model.armJoint(i).lower, model.armJoint(i).upper);
  return q;
}

JointVector middleOfLimits(const ArmModel& model) {
  JointVector q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.armJoint(i);
    q[i] = std::isfinite(j.lower) && std::isfinite(j.upper) ? 0.5 * (j.lower + j.upper) : 0.0;
  }
  return q;
}

// Deterministic starts: the seed, the preferred posture, then points spread over the limits.
std::vector<JointVector> starts(const ArmModel& model, const JointVector& seed, const JointVector& preferred) {
  std::vector<JointVector> out{clampToLimits(model, seed), clampToLimits(model, preferred)};
  const double fractions[] = {0.25, 0.75, 0.1, 0.9, 0.5};
  for (int k = 0; k < 6; ++k) {
    JointVector q(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& j = model.armJoint(i);
      const double f = fractions[(k + i) % 5];
      q[i] = std::isfinite(j.lower) && std::isfinite(j.upper) ? j.lower + f * (j.upper - j.lower) : (f - 0.5) * 2.0 * M_PI;
    }
    out.push_back(q);
  }
  return out;
}

struct Attempt {
  JointVector q;
  double error;
  int iterations;
};

Attempt descend(const ArmModel& model, const core::Vec3& target, double roll, JointVector q, const JointVector& preferred,
                const IkOptions& o) {
  const int n = model.dof();
  const int last = n - 1;
  // The task: 3 position rows and one row holding the last joint at the roll.
  const auto taskError = [&](const JointVector& x) {
    Eigen::Matrix<double, 4, 1> e;
    e.head<3>() = target - tipPose(model, x).translation();
    e[3] = roll - x[last];
    return e;
  };
  Eigen::Matrix<double, 4, 1> e = taskError(q);
  double lambda = o.damping;
  int it = 0;
  for (; it < o.maxIterations && e.norm() >= o.tolerance; ++it) {
    Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::ColMajor, 4, kMaxDof> A(4, n);
    A.topRows<3>() = tipJacobian(model, q).topRows<3>();
    A.row(3).setZero();
    A(3, last) = 1.0;
    // Joints at a limit and pushed past it drop out of this step (an active set), so the others
    // keep working instead of the clamp undoing the step.
    const JointVector free = A.transpose() * e;
    for (int i = 0; i < n; ++i) {
      const Joint& j = model.armJoint(i);
      if ((q[i] <= j.lower + 1e-12 && free[i] < 0) || (q[i] >= j.upper - 1e-12 && free[i] > 0)) A.col(i).setZero();
    }
    // Levenberg–Marquardt: take the damped step when it lowers the error, else damp harder.
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      const Eigen::Matrix4d AAt = A * A.transpose() + lambda * lambda * Eigen::Matrix4d::Identity();
      const auto solver = AAt.ldlt();
      JointVector dq = A.transpose() * solver.solve(e);
      // Null-space motion toward the preferred posture, once the task is nearly met.
      if (e.norm() < 1e-2) {
        const JointVector pull = o.nullSpaceGain * (preferred - q);
        dq += pull - A.transpose() * solver.solve(A * pull);
      }
      const JointVector candidate = clampToLimits(model, q + dq);
      const Eigen::Matrix<double, 4, 1> ec = taskError(candidate);
      if (ec.norm() < e.norm()) {
        q = candidate;
        e = ec;
        lambda = std::max(lambda * 0.5, 1e-9);
        improved = true;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;  // a local minimum (a limit or the edge of reach)
  }
  return {q, e.norm(), it};
}

}  // namespace

IkResult solvePositionIkNumeric(const ArmModel& model, const core::Vec3& target, double roll, const JointVector& seed,
                                const IkOptions& options) {
  const JointVector preferred = options.preferred.size() == model.dof() ? options.preferred : middleOfLimits(model);
  IkResult result;
  result.positionError = INFINITY;
  int iterations = 0;
  for (const JointVector& start : starts(model, seed, preferred)) {
    const Attempt a = descend(model, target, roll, start, preferred, options);
    iterations += a.iterations;
    const double positionError = (tipPose(model, a.q).translation() - target).norm();
    if (positionError < result.positionError) {
      result.q = a.q;
      result.positionError = positionError;
    }
    if (a.error < options.tolerance) break;
  }
  result.iterations = iterations;
  const double rollError = std::abs(roll - result.q[model.dof() - 1]);
  result.status = result.positionError < options.tolerance && rollError < options.tolerance ? IkStatus::Solved : IkStatus::Unreachable;
  return result;
}

double bestRoll(const ArmModel& model, const JointVector& q, const core::Mat3& target) {
  // R(θ) = A · Rot(k, θ) · B with A the last joint's frame, B the rest of the chain. The angle
  // between R(θ) and R* is smallest where trace(M Rot(k, θ)) is largest, M = B R*ᵀ A:
  // trace = tr M + sinθ tr(M K) + (1 - cosθ) tr(M K²)  →  θ = atan2(tr(M K), -tr(M K²)).
  const int last = model.dof() - 1;
  const ChainFrames F = chainFrames(model, q);
  const core::Mat3 A = F.frame[last].linear();
  const core::Mat3 B = (F.frame[last] * Eigen::AngleAxisd(q[last], model.armJoint(last).axis)).linear().transpose() * F.tip.linear();
  const core::Mat3 M = B * target.transpose() * A;
  const core::Vec3 k = model.armJoint(last).axis;
  core::Mat3 K;
  K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  const double theta = std::atan2((M * K).trace(), -(M * K * K).trace());
  const Joint& j = model.armJoint(last);
  // Prefer the turn nearest the current value that is within the limits.
  double best = theta + 2.0 * M_PI * std::round((q[last] - theta) / (2.0 * M_PI));
  if (best > j.upper) best -= 2.0 * M_PI;
  if (best < j.lower) best += 2.0 * M_PI;
  return std::clamp(best, j.lower, j.upper);
}

IkResult solvePoseIk(const ArmModel& model, const core::Pose& target, const JointVector& seed, const SlewPlanarIk* analytic,
                     const IkOptions& options) {
  const core::Vec3 p = target.translation();
  const int last = model.dof() - 1;
  std::vector<JointVector> candidates;
  IkResult fallback;
  if (analytic) {
    candidates = analytic->solve(p, seed[last]);
  } else {
    // Alternate position IK and the best roll: exact for arms whose roll does not move the tip.
    // Only the position decides reachability here: the roll is refitted below anyway. Converge
    // far below the tolerance: near a stretched elbow, 1e-6 m leaves 1e-4 rad in the joints.
    IkOptions tight = options;
    tight.tolerance = std::min(options.tolerance, 1e-9);
    tight.maxIterations = std::max(options.maxIterations, 300);
    JointVector q = seed;
    for (int round = 0; round < 3; ++round) {
      fallback = solvePositionIkNumeric(model, p, bestRoll(model, q, target.linear()), q, tight);
      q = fallback.q;
      if (fallback.positionError >= options.tolerance) break;
    }
    if (fallback.positionError < options.tolerance) candidates.push_back(q);
  }
  if (candidates.empty()) {
    // Out of reach: report the closest joints the numeric solver finds.
    IkResult r = analytic ? solvePositionIkNumeric(model, p, seed[last], seed, options) : fallback;
    r.status = IkStatus::Unreachable;
    r.q[last] = bestRoll(model, r.q, target.linear());
    r.orientationError = core::rotationAngleBetween(tipPose(model, r.q).linear(), target.linear());
    return r;
  }
  IkResult best;
  double bestScore = INFINITY;
  for (JointVector q : candidates) {
    q[last] = bestRoll(model, q, target.linear());
    const core::Pose M = tipPose(model, q);
    const double angle = core::rotationAngleBetween(M.linear(), target.linear());
    // Orientation decides; within 1e-6 rad the candidate nearest the seed wins.
    const double score = std::round(angle * 1e6) + 1e-3 * (q - seed).norm() / (1.0 + (q - seed).norm());
    if (score < bestScore) {
      bestScore = score;
      best.q = q;
      best.positionError = (M.translation() - p).norm();
      best.orientationError = angle;
    }
  }
  best.status = best.positionError < options.tolerance ? IkStatus::Solved : IkStatus::Unreachable;
  return best;
}

}  // namespace panelsim::model
