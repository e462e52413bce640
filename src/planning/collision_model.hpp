#pragma once
// The collision geometry of the robot's model of a world (the arm and the scene as drawn: planning
// never sees the truth), compiled once and then shared read-only by every scene, planner and
// thread (as model::RobotModel is): one FCL BVH model per arm link and per body of the
// environment, the allowed-collision matrix, and the motion bounds that turn a joint-space step
// into a workspace distance.
//
// Geometry: BVH meshes with OBBRSS nodes (not convex pieces). The project's meshes are small
// (≤ 110 triangles per arm link, ≤ 300 for the panel and devices) and not convex (the panel with its boss and
// marker plates, the socket's bore); OBBRSS trees answer collision and distance on them directly,
// and FCL traverses OBBRSS pairs in relative coordinates without copying vertices. A BVH is a
// surface, so a link wholly inside a closed obstacle touches no triangle: the scene catches that
// case with a containment test (scene.hpp).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "model/collision_pairs.hpp"
#include "model/robot_model.hpp"
#include "planning/link_kinematics.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace panelsim::planning {

// Arm bodies are few (the ARM5E has 7 links with geometry); fixed-size arrays keep a validity
// check free of allocations.
constexpr int kMaxArmBodies = 16;
// Joint-space coordinates of the motion bounds: the arm joints, then the jaw opening.
constexpr int kMaxMotionAxes = model::kMaxDof + 1;

// A rigid piece of geometry in its own frame.
struct CollisionShape {
  std::shared_ptr<const fcl::CollisionGeometry<double>> geometry;
  model::TriangleMesh mesh;    // the triangles the BVH was built from (containment tests)
  Eigen::AlignedBox3d box;     // of the vertices, in the body frame
};

struct ArmBody {
  std::string name;  // the URDF link
  int link = -1;     // index in ArmModel::links
  CollisionShape shape;
  // Bound on how far any point of this body moves per radian (or metre) of each motion axis,
  // whatever the other joints do: the chain length from the axis's joint to the body plus the
  // body's radius (0 for axes that do not move it). See motion.hpp.
  std::array<double, kMaxMotionAxes> reach{};
  bool moves() const;  // with any axis
  bool gripper = false;  // beyond the last arm joint (palm and jaws): may touch a grasped object
};

// Where an environment body is attached: its frame.
enum class Mount { Panel, Valve, HotStab, Vehicle };

struct EnvironmentBody {
  std::string name;  // "panel", "valve", "hotstab_connector", "hotstab_socket", "vehicle", or the obstacle's name
  Mount mount = Mount::Panel;
  core::Pose mountMbody = core::Pose::Identity();  // e.g. pMx for a panel obstacle
  CollisionShape shape;
};

// A pair the scene must check: two arm bodies, or an arm body and an environment body.
struct BodyPair {
  int arm = -1;
  int other = -1;
  bool self = false;  // other is an arm body (else an environment body)
};

class CollisionModel {
 public:
  // Builds the BVHs from the robot model's meshes (the scene as drawn). Throws core::InputError for an arm with more than
  // kMaxArmBodies links with geometry, or a mesh FCL cannot use (no triangles).
  explicit CollisionModel(std::shared_ptr<const model::RobotModel> robot);

  const model::RobotModel& robot() const { return *robot_; }
  const std::shared_ptr<const model::RobotModel>& robotPtr() const { return robot_; }
  const model::ArmModel& arm() const { return robot_->arm; }
  const std::vector<ArmBody>& armBodies() const { return arm_; }
  const std::vector<EnvironmentBody>& environment() const { return environment_; }
  int environmentIndex(const std::string& name) const;  // -1 when absent
  int motionAxes() const { return arm().dof() + (arm().gripperJoint >= 0 ? 1 : 0); }

  const LinkKinematics& kinematics() const { return kinematics_; }

  // The allowed-collision matrix, as the list of pairs that ARE checked: every arm body against
  // every environment body, except a body that never moves against the vehicle it is mounted in
  // (part0 sits inside the hull); and the self pairs of model::selfCollisionCandidates (the rule
  // the physics shares, model/collision_pairs.hpp) less those whose meshes overlap at every one of
  // model::allowedCollisionSamples() (part0's casing and part2's shoulder hub), which are listed
  // in alwaysTouching().
  const std::vector<BodyPair>& checkedPairs() const { return pairs_; }
  const std::vector<std::string>& alwaysTouching() const { return alwaysTouching_; }
  std::string pairName(const BodyPair& p) const;  // "part3–panel"

  // The whole arm's bound: no point of any body moves more than this per unit of axis i.
  double axisReach(int axis) const { return axisReach_[axis]; }

 private:
  bool alwaysInContact(int a, int b, const std::vector<model::ArmSample>& samples) const;

  std::shared_ptr<const model::RobotModel> robot_;
  std::vector<ArmBody> arm_;
  std::vector<EnvironmentBody> environment_;
  LinkKinematics kinematics_;
  std::vector<BodyPair> pairs_;
  std::vector<std::string> alwaysTouching_;
  std::array<double, kMaxMotionAxes> axisReach_{};
};

}  // namespace panelsim::planning
