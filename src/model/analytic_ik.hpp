#pragma once
// Closed-form position + roll IK for arms shaped like the ARM5E: a slew joint, two parallel
// joints perpendicular to it (shoulder and elbow: a planar two-link arm), and a last joint whose
// axis passes through the tip (the wrist roll, which does not move the tip). The geometry is read
// from the model, not hard-coded; fromModel() says when an arm does not have this shape.
#include <optional>
#include <vector>

#include "model/arm_model.hpp"

namespace panelsim::model {

class SlewPlanarIk {
 public:
  static std::optional<SlewPlanarIk> fromModel(const ArmModel& model);

  // Every joint vector within limits that puts the tip at `target` (base frame) with the last
  // joint at `roll` (shifted by 2π into its limits where possible): up to two slew branches times
  // two elbow branches. Empty when out of reach.
  std::vector<JointVector> solve(const core::Vec3& target, double roll) const;

 private:
  Joint joints_[4];      // copies (limits), so the solver is a value independent of the model
  core::Pose L1_;         // base M joint-0 frame (at zero)
  core::Vec3 z0_;         // slew axis, in L1
  core::Vec3 n_;          // shoulder axis, in L1 at zero slew
  double sign3_ = 1.0;    // elbow axis = sign3 * n
  core::Vec3 J2_;         // shoulder joint origin, in L1
  core::Vec3 u_, w_;      // basis of the arm plane (perpendicular to n), in L1
  double tipAlongN_ = 0;  // the tip's constant component along n
  Eigen::Vector2d a_, b_; // shoulder→elbow and elbow→tip, in the plane, at zero
};

}  // namespace panelsim::model
