#pragma once
// The arm's link poses compiled for collision checking. model::linkPoses is general and clear
// but costs ≈ 2.5 µs (it resolves every joint's source by search, rotates with AngleAxis and
// re-expresses all links at the end); a validity check has a budget of ≈ 2 µs in all. This is
// the same computation flattened once: each link knows its parent and which coordinate of
// [q, jaw] drives it, with mimic factors folded in. Tested against model::linkPoses.
#include <vector>

#include "model/arm_model.hpp"

namespace panelsim::planning {

constexpr int kMaxLinks = 32;

class LinkKinematics {
 public:
  // Throws core::InputError for an arm with more than kMaxLinks links.
  explicit LinkKinematics(const model::ArmModel& arm);

  int linkCount() const { return static_cast<int>(steps_.size()); }
  // bMl for every link (indexed like ArmModel::links) into `bMl[0 .. linkCount())`.
  void compute(const model::JointVector& q, double jaw, core::Pose* bMl) const;

 private:
  struct Step {
    int parent = -1;            // -1: the root, placed at rootPose
    core::Mat3 R0;              // parent M joint frame, at zero
    core::Vec3 t0;
    model::JointType type = model::JointType::Fixed;
    core::Vec3 axis = core::Vec3::UnitZ();
    int principal = -1;         // k when axis = ±e_k
    int source = -1;            // index into [q, jaw], or -1
    double multiplier = 1.0;    // joint value = multiplier · source + offset
    double offset = 0.0;
  };
  std::vector<Step> steps_;
  core::Pose bMroot_;
  int dof_ = 0;
};

}  // namespace panelsim::planning
