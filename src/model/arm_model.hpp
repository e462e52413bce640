#pragma once
// The arm as a constant model, loaded once from a URDF (urdfdom) and shared by every trial and
// thread. Works for any serial URDF arm: the actuated joints on the path from the base link to the
// tip link are the arm's joints (q), and at most one actuated joint off that path is the gripper
// (the jaw opening); mimic joints follow their source. Everything else must be fixed.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "model/mesh.hpp"

namespace panelsim::model {

constexpr int kMaxDof = 8;
// Joint vectors and Jacobians live on the stack: planning evaluates kinematics ~10^6 times a second.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

enum class JointType { Fixed, Revolute, Continuous, Prismatic };
const char* jointTypeName(JointType type);  // as URDF writes it: "revolute", ...

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parentLink = -1;
  int childLink = -1;
  core::Pose origin = core::Pose::Identity();  // parent link M joint frame, at zero position
  core::Vec3 axis = core::Vec3::UnitZ();        // unit, in the joint frame
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double maxVelocity = 0.0;  // 0 when the URDF gives none
  double maxEffort = 0.0;
  int mimicOf = -1;  // index of the joint this one copies, or -1
  double mimicMultiplier = 1.0;
  double mimicOffset = 0.0;
  bool actuated() const { return type != JointType::Fixed && mimicOf < 0; }
};

struct Inertial {
  double mass = 0.0;
  core::Vec3 com = core::Vec3::Zero();            // in the link frame
  core::Mat3 inertia = core::Mat3::Zero();        // about the COM, in the link frame's axes
};

struct LinkGeometry {
  MeshRef ref;
  TriangleMesh mesh;  // in the link frame; empty when it could not be loaded (see warnings)
};

struct Link {
  std::string name;
  int parentJoint = -1;  // -1 for the root
  Inertial inertial;
  std::vector<LinkGeometry> visuals;
  std::vector<LinkGeometry> collisions;
};

// What to do when a link's mesh file is missing or unreadable; Skip reads no mesh at all (the
// chain, limits and inertials only: the world loader sizes its per-joint keys with it).
enum class MeshPolicy { Require, Warn, Skip };

struct ArmModel {
  std::string name;
  std::string source;        // the URDF file
  std::vector<Link> links;   // parents before children
  std::vector<Joint> joints; // joints[i] is the parent joint of some link; parents before children
  int baseLink = -1;
  int tipLink = -1;
  std::vector<int> armJoints;  // q[i] drives joints[armJoints[i]], from base to tip
  int gripperJoint = -1;       // the jaw opening (drives its mimics), or -1
  std::vector<std::string> warnings;  // e.g. meshes that were skipped under MeshPolicy::Warn

  int dof() const { return static_cast<int>(armJoints.size()); }
  int linkIndex(const std::string& name) const;   // -1 when absent
  int jointIndex(const std::string& name) const;  // -1 when absent
  const Joint& armJoint(int i) const { return joints[armJoints[i]]; }
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  // Total mass of the links that move with the arm joints (kg).
  double movingMass() const;
};

// Loads `urdf` and extracts the chain base→tip. Throws core::InputError (naming the file and
// urdfdom's reason) for a file that does not parse, unknown links, or a URDF that is not a
// serial chain between them.
ArmModel loadArmModel(const std::filesystem::path& urdf, const std::string& baseLink, const std::string& tipLink,
                      MeshPolicy meshes = MeshPolicy::Require);

}  // namespace panelsim::model
