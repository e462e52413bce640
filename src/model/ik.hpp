#pragma once
// Inverse kinematics. An unreachable target is a result (status Unreachable, with the closest
// joints found and their residual), never an exception.
//
//  (a) position + wrist roll: the tip origin at a point, the last joint at a given angle.
//      Numeric damped least squares with joint limits and a preferred-posture null space works
//      for any chain; SlewPlanarIk (analytic_ik.hpp) solves ARM5E-like arms in closed form.
//  (b) q = IK(bMe) as the seed paper uses it: a 4-DOF arm cannot reach every pose, so it
//      returns the best-fitting joints: the position exactly when reachable, then the roll that
//      best matches the orientation; the residuals are reported.
#include <string>
#include <vector>

#include "model/arm_model.hpp"

namespace panelsim::model {

enum class IkStatus { Solved, Unreachable };

struct IkResult {
  IkStatus status = IkStatus::Unreachable;
  JointVector q;
  double positionError = 0.0;     // m, |p(q) - p*|
  double orientationError = 0.0;  // rad, for pose IK (0 for position IK)
  int iterations = 0;
  bool solved() const { return status == IkStatus::Solved; }
};

struct IkOptions {
  int maxIterations = 100;
  double tolerance = 1e-6;         // m (and rad for the roll row)
  double damping = 1e-3;           // DLS damping λ (m)
  double nullSpaceGain = 0.2;      // pull toward the preferred posture, per iteration
  JointVector preferred;           // empty: the middle of the joint limits
};

// (a), numerically: projected Levenberg–Marquardt. Tries the seed first, then a fixed list of
// starts (so the answer is deterministic); Solved when the error is under tolerance within the
// limits. Known weakness: a target whose joints lie within ~1e-3 rad of a limit can end pinned on
// that limit with a residual of ~1e-4 m (reported as Unreachable); SlewPlanarIk is exact there.
IkResult solvePositionIkNumeric(const ArmModel& model, const core::Vec3& target, double roll, const JointVector& seed,
                                const IkOptions& options = {});

// The joint value of the last arm joint that best aligns the tip orientation with R* (the other
// joints fixed at q). Closed form for a revolute last joint.
double bestRoll(const ArmModel& model, const JointVector& q, const core::Mat3& target);

class SlewPlanarIk;

// (b). With `analytic` given (and valid for the model), its closed form supplies the position
// solutions; otherwise the numeric solver does, from the seed. Among the solutions the one with
// the smallest orientation residual wins; ties go to the one nearest the seed.
IkResult solvePoseIk(const ArmModel& model, const core::Pose& target, const JointVector& seed,
                     const SlewPlanarIk* analytic = nullptr, const IkOptions& options = {});

}  // namespace panelsim::model
