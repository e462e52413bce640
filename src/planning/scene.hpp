#pragma once
// A collision scene: the constant CollisionModel with its environment placed in the arm base
// frame. The planner works on the robot's belief (ScenePose::fromObjectEstimate, from the
// estimated bMo of a device); `panelsim check` on the world as its file states it
// (ScenePose::fromWorld). A Scene never changes after construction, so one scene may be queried
// from many threads at once (OMPL's PRM checks states from two).
//
// A validity check runs in three stages, each a public function so the benchmark can time them
// apart: kinematics (armPoses), broadphase (a box test per pair: with ~50 pairs that is as fast as
// an FCL broadphase manager, ../shared/FACTS.md) and narrowphase (fcl::collide on the surviving
// pairs, stopping at the first contact). The box test is the axis-aligned boxes first, then, for
// pairs whose axis-aligned boxes overlap, the separating-axis test of the bodies' own oriented
// boxes: a long link's axis-aligned box is loose once it turns, and without the second test the
// shoulder's pair with the hull (5 mm apart by design) reached fcl::collide in 84% of random
// states at ≈ 10 µs each (FCL's PCA-fitted box around the hull is loose too).
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/collision_model.hpp"

namespace panelsim::planning {

// Where the environment is, in the arm base frame b.
struct ScenePose {
  core::Pose bMp = core::Pose::Identity();  // panel (and its obstacles)
  core::Pose bMv = core::Pose::Identity();  // valve object frame
  core::Pose bMh = core::Pose::Identity();  // hot-stab object frame (connector seated, and socket)
  core::Pose bMa = core::Pose::Identity();  // vehicle

  // As the world file states it: the nominal scene of the robot model (what `panelsim check` checks).
  static ScenePose fromWorld(const model::RobotModel& robot);
  // The robot's belief: the panel placed rigidly from an estimate of one device's object frame
  // (bMo = bMc · cMo from the camera); the other device follows the panel. The vehicle is where
  // the arm's mount puts it (bMa = aMb⁻¹).
  static ScenePose fromObjectEstimate(const model::RobotModel& robot, model::Task task, const core::Pose& bMo);
  // The same from an estimate of the panel itself (bMp); the devices follow it. A caller with an
  // estimate of each device sets bMv and bMh afterwards.
  static ScenePose fromPanelEstimate(const model::RobotModel& robot, const core::Pose& bMp);
};

// Poses of the arm bodies (indexed like CollisionModel::armBodies) in the base frame.
struct ArmPoses {
  std::array<core::Pose, kMaxArmBodies> bMl;
  std::array<Eigen::AlignedBox3d, kMaxArmBodies> box;  // in the base frame
};

// A body's own box (its vertices' bounds in its frame), placed in the base frame.
struct OrientedBox {
  core::Mat3 R;       // axes
  core::Vec3 centre;
  core::Vec3 half;    // half sizes along the axes
  static OrientedBox of(const Eigen::AlignedBox3d& local, const core::Pose& M);
};
// The separating-axis test (15 axes) of two oriented boxes.
bool overlap(const OrientedBox& a, const OrientedBox& b);

// The pairs left by the broadphase, as indices into Scene::pairs().
struct PairList {
  std::array<std::uint16_t, 512> index;
  int count = 0;
};

// A contact found at one configuration.
struct Contact {
  BodyPair pair;
  std::string pairName;  // "part3–panel"
  // m: how deep the deepest vertex of either body lies inside the other (mesh_queries.hpp). FCL's
  // own contact depths are per triangle pair and meaningless for long thin triangles (the valve's
  // T-bar touched by a jaw reported 8 cm, the bar's length). 0 when the bodies cross edge to edge
  // with no vertex inside.
  double depth = 0.0;
};

// The closest pair at one configuration.
struct Clearance {
  double distance = 0.0;  // m; 0 when in contact
  std::string pairName;
};

class Scene {
 public:
  Scene(std::shared_ptr<const CollisionModel> model, const ScenePose& pose);

  // Lets the gripper (palm and jaws) touch one environment body: the object it grasps at a
  // manipulation waypoint, which the jaws close on by design.
  void allowGripperContact(const std::string& environmentBody);

  const CollisionModel& model() const { return *model_; }
  const std::shared_ptr<const CollisionModel>& modelPtr() const { return model_; }
  const ScenePose& pose() const { return pose_; }
  const std::vector<BodyPair>& pairs() const { return pairs_; }
  const core::Pose& environmentPose(int e) const { return bMenv_[e]; }  // base M environment body

  // The three stages of a check.
  void armPoses(const model::JointVector& q, double jaw, ArmPoses& out) const;
  void broadphase(const ArmPoses& poses, PairList& out) const;
  bool narrowphaseFree(const ArmPoses& poses, const PairList& candidates) const;

  // True when no checked pair touches (and no arm body lies inside a closed obstacle).
  bool isFree(const model::JointVector& q, double jaw) const;
  // How many isFree calls this scene has answered (a copy starts from 0): plan reports it, and the
  // benchmark splits a plan's time with it.
  std::uint64_t checks() const { return checks_.count.load(std::memory_order_relaxed); }
  // The deepest contact at q, or none.
  std::optional<Contact> deepestContact(const model::JointVector& q, double jaw) const;
  // The smallest distance over the checked pairs (FCL mesh distance, pruned by box distances).
  Clearance clearance(const model::JointVector& q, double jaw) const;
  // Distance of one pair (m, 0 in contact), and a lower bound of it from the boxes.
  double pairDistance(const ArmPoses& poses, const BodyPair& p) const;
  double pairBoxDistance(const ArmPoses& poses, const BodyPair& p) const;
  bool pairInContact(const ArmPoses& poses, const BodyPair& p) const;
  double penetrationDepth(const ArmPoses& poses, const BodyPair& p) const;

 private:
  const core::Pose& otherPose(const ArmPoses& poses, const BodyPair& p) const;
  const Eigen::AlignedBox3d& otherBox(const ArmPoses& poses, const BodyPair& p) const;
  const CollisionShape& otherShape(const BodyPair& p) const;
  bool boxesOverlap(const ArmPoses& poses, const BodyPair& p) const;
  bool insideClosedObstacle(const ArmPoses& poses, const BodyPair& p) const;

  std::shared_ptr<const CollisionModel> model_;
  ScenePose pose_;
  std::vector<core::Pose> bMenv_;
  std::vector<Eigen::AlignedBox3d> envBox_;
  std::vector<OrientedBox> envObb_;
  std::vector<BodyPair> pairs_;
  struct Counter {
    mutable std::atomic<std::uint64_t> count{0};
    Counter() = default;
    Counter(const Counter&) {}
    Counter& operator=(const Counter&) { return *this; }
  } checks_;
};

// The box of `local` (in a body frame) after placing the body at M.
Eigen::AlignedBox3d transformedBox(const Eigen::AlignedBox3d& local, const core::Pose& M);

}  // namespace panelsim::planning
