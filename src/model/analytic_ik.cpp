#include "model/analytic_ik.hpp"

#include <cmath>

#include "model/kinematics.hpp"

namespace panelsim::model {
namespace {

constexpr double kStructureTolerance = 1e-9;

bool isRevolute(const Joint& j) { return j.type == JointType::Revolute || j.type == JointType::Continuous; }

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Brings an angle into [lower, upper] by whole turns where possible; NaN when no turn fits.
double intoLimits(double angle, const Joint& joint) {
  if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper)) return std::remainder(angle, 2.0 * M_PI);
  const double eps = 1e-12;
  double a = angle - 2.0 * M_PI * std::ceil((angle - joint.upper - eps) / (2.0 * M_PI));
  return a >= joint.lower - eps ? a : std::nan("");
}

}  // namespace

std::optional<SlewPlanarIk> SlewPlanarIk::fromModel(const ArmModel& model) {
  if (model.dof() != 4) return std::nullopt;
  for (int i = 0; i < 4; ++i)
    if (!isRevolute(model.armJoint(i))) return std::nullopt;
  const ChainFrames F = chainFrames(model, JointVector::Zero(4));
  SlewPlanarIk ik;
  for (int i = 0; i < 4; ++i) ik.joints_[i] = model.armJoint(i);
  ik.L1_ = F.frame[0];
  const core::Pose L1inv = ik.L1_.inverse();
  ik.z0_ = model.armJoint(0).axis;
  const auto axisInL1 = [&](int i) -> core::Vec3 { return L1inv.linear() * (F.frame[i].linear() * model.armJoint(i).axis); };
  ik.n_ = axisInL1(1);
  const core::Vec3 n3 = axisInL1(2);
  const core::Vec3 w4 = axisInL1(3);
  ik.J2_ = L1inv * F.frame[1].translation();
  const core::Vec3 J3 = L1inv * F.frame[2].translation();
  const core::Vec3 J4 = L1inv * F.frame[3].translation();
  const core::Vec3 T = L1inv * F.tip.translation();
  // The shape: shoulder ⟂ slew, elbow ∥ shoulder, tip on the wrist axis.
  if (std::abs(ik.n_.dot(ik.z0_)) > kStructureTolerance) return std::nullopt;
  if (ik.n_.cross(n3).norm() > kStructureTolerance) return std::nullopt;
  if ((T - J4).cross(w4).norm() > kStructureTolerance) return std::nullopt;
  ik.sign3_ = n3.dot(ik.n_) > 0 ? 1.0 : -1.0;
  ik.u_ = ik.z0_.cross(ik.n_).normalized();
  ik.w_ = ik.n_.cross(ik.u_);
  ik.tipAlongN_ = ik.n_.dot(T);
  const auto plane = [&](const core::Vec3& v) { return Eigen::Vector2d(ik.u_.dot(v), ik.w_.dot(v)); };
  ik.a_ = plane(J3 - ik.J2_);
  ik.b_ = plane(T - J3);
  if (ik.a_.norm() < 1e-6 || ik.b_.norm() < 1e-6) return std::nullopt;
  return ik;
}

std::vector<JointVector> SlewPlanarIk::solve(const core::Vec3& target, double roll) const {
  std::vector<JointVector> out;
  const core::Vec3 p = L1_.inverse() * target;
  // Slew: the arm plane (rotated by q0 about z0) must contain the target:
  //   (R(z0, q0) n) · p = tipAlongN,  with R(q0) n = cos q0 n + sin q0 (z0 × n).
  const core::Vec3 e2 = z0_.cross(n_);
  const double x = n_.dot(p), y = e2.dot(p);
  const double rho = std::hypot(x, y);
  if (rho < 1e-12 || std::abs(tipAlongN_) > rho) return out;
  const double theta = std::atan2(y, x);
  const double spread = std::acos(std::clamp(tipAlongN_ / rho, -1.0, 1.0));
  const double la = a_.norm(), lb = b_.norm();
  const double gamma0 = std::atan2(cross2(a_, b_), a_.dot(b_));
  for (const double slewSign : {1.0, -1.0}) {
    const double q0 = theta + slewSign * spread;
    const core::Vec3 p1 = Eigen::AngleAxisd(-q0, z0_) * p;  // target in link 1
    const core::Vec3 d = p1 - J2_;
    const Eigen::Vector2d t(u_.dot(d), w_.dot(d));
    const double c = (t.squaredNorm() - la * la - lb * lb) / (2.0 * la * lb);
    if (std::abs(c) > 1.0 + 1e-12) continue;
    const double base = std::acos(std::clamp(c, -1.0, 1.0));
    for (const double elbowSign : {1.0, -1.0}) {
      const double phi = elbowSign * base - gamma0;  // rotation of the elbow about n
      const Eigen::Vector2d v = a_ + Eigen::Rotation2Dd(phi) * b_;
      const double q1 = std::atan2(cross2(v, t), v.dot(t));
      JointVector q(4);
      q << intoLimits(q0, joints_[0]), intoLimits(q1, joints_[1]), intoLimits(sign3_ * phi, joints_[2]),
          intoLimits(roll, joints_[3]);
      if (!q.allFinite()) continue;
      bool duplicate = false;
      for (const auto& other : out) duplicate = duplicate || (other - q).norm() < 1e-9;
      if (!duplicate) out.push_back(q);
      if (base < 1e-12) break;  // both elbow branches coincide
    }
    if (spread < 1e-12) break;  // both slew branches coincide
  }
  return out;
}

}  // namespace panelsim::model
