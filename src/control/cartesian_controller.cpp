#include "control/cartesian_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "model/kinematics.hpp"

namespace panelsim::control {

CartesianController::CartesianController(const model::ArmModel& arm, CartesianGains gains, model::JointVector preferred)
    : arm_(arm), gains_(gains), preferred_(std::move(preferred)) {}

CartesianStep CartesianController::step(const model::JointVector& q, const core::Vec3& target, double wristRoll) const {
  const int n = arm_.dof();
  const int last = n - 1;
  CartesianStep out;
  const core::Vec3 error = target - model::tipPose(arm_, q).translation();
  out.distance = error.norm();
  out.reached = out.distance <= gains_.tolerance;

  Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::ColMajor, 4, model::kMaxDof> A(4, n);
  A.topRows<3>() = model::tipJacobian(arm_, q).topRows<3>();
  A.row(3).setZero();
  A(3, last) = 1.0;
  Eigen::Matrix<double, 4, 1> v;
  v.head<3>() = gains_.gain * error;
  v[3] = gains_.gain * (wristRoll - q[last]);
  const double d2 = gains_.damping * gains_.damping;
  const auto solver = (A * A.transpose() + d2 * Eigen::Matrix4d::Identity()).ldlt();
  model::JointVector qdot = A.transpose() * solver.solve(v);
  // The pull toward the preferred posture goes through the exact null space of the task (I − A⁺A =
  // N·Nᵀ, N the right singular vectors past A's rank): through the damped inverse it would leak
  // d²(AᵀA + d²I)⁻¹·pull into the tool's motion and hold a redundant arm short of its waypoint. A
  // 4-joint arm has a null space only at a singularity.
  const Eigen::JacobiSVD<decltype(A)> svd(A, Eigen::ComputeFullV);
  const auto N = svd.matrixV().rightCols(n - static_cast<int>(svd.rank()));
  const model::JointVector pull = gains_.nullSpaceGain * (preferred_ - q);
  qdot += N * (N.transpose() * pull);

  // Limits: no motion further into a joint limit once within the margin of it.
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = arm_.armJoint(i);
    if ((q[i] <= j.lower + gains_.limitMargin && qdot[i] < 0) || (q[i] >= j.upper - gains_.limitMargin && qdot[i] > 0)) qdot[i] = 0.0;
  }
  // Speed: scale the whole vector so the fastest joint moves at most maxJointVelocity, keeping
  // the direction of the end-effector's motion.
  const double fastest = qdot.cwiseAbs().maxCoeff();
  if (fastest > gains_.maxJointVelocity) qdot *= gains_.maxJointVelocity / fastest;
  out.qdot = qdot;
  return out;
}

}  // namespace panelsim::control
