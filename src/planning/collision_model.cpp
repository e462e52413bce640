#include "planning/collision_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "model/collision_pairs.hpp"

namespace panelsim::planning {
namespace {

CollisionShape makeShape(const model::TriangleMesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) throw core::InputError({mesh.source, 0}, "", what + ": the mesh has no triangles to collide with");
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  CollisionShape shape;
  shape.geometry = bvh;
  shape.mesh = mesh;
  shape.box = mesh.bounds();
  return shape;
}

// A link's collision meshes as one (they are all in the link frame).
model::TriangleMesh linkMesh(const model::Link& link) {
  model::TriangleMesh out;
  for (const auto& c : link.collisions) {
    if (out.source.empty()) out.source = c.mesh.source;
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), c.mesh.vertices.begin(), c.mesh.vertices.end());
    for (const auto& t : c.mesh.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

// The motion axis a joint follows (arm joint i → i, the gripper → dof) and by what factor, or
// axis -1 for a fixed joint.
std::pair<int, double> motionAxis(const model::ArmModel& arm, int j) {
  const model::Joint& joint = arm.joints[j];
  if (joint.type == model::JointType::Fixed) return {-1, 0.0};
  if (joint.mimicOf >= 0) {
    const auto [axis, factor] = motionAxis(arm, joint.mimicOf);
    return {axis, factor * std::abs(joint.mimicMultiplier)};
  }
  if (j == arm.gripperJoint) return {arm.dof(), 1.0};
  for (int i = 0; i < arm.dof(); ++i)
    if (arm.armJoints[i] == j) return {i, 1.0};
  return {-1, 0.0};
}

// Per axis, the farthest any point of `link` can be from a point on the axis of each joint above
// it: the lengths of the fixed offsets from that joint down to the link (triangle inequality,
// whatever the joints between do) plus the link's radius. A prismatic joint moves points by
// exactly its own travel.
std::array<double, kMaxMotionAxes> linkReach(const model::ArmModel& arm, int link, double radius) {
  std::array<double, kMaxMotionAxes> reach{};
  double below = radius;  // bound from the current joint's origin to the link's points
  for (int l = link; arm.links[l].parentJoint >= 0;) {
    const int j = arm.links[l].parentJoint;
    const model::Joint& joint = arm.joints[j];
    const auto [axis, factor] = motionAxis(arm, j);
    if (axis >= 0) reach[axis] += factor * (joint.type == model::JointType::Prismatic ? 1.0 : below);
    below += joint.origin.translation().norm();
    l = joint.parentLink;
  }
  return reach;
}

bool isAncestor(const model::ArmModel& arm, int ancestor, int link) {
  for (int l = link; arm.links[l].parentJoint >= 0;) {
    l = arm.joints[arm.links[l].parentJoint].parentLink;
    if (l == ancestor) return true;
  }
  return false;
}

}  // namespace

bool ArmBody::moves() const {
  for (double r : reach)
    if (r > 0.0) return true;
  return false;
}

CollisionModel::CollisionModel(std::shared_ptr<const model::RobotModel> robot) : robot_(std::move(robot)), kinematics_(robot_->arm) {
  const model::ArmModel& arm = robot_->arm;
  const int wrist = arm.dof() > 0 ? arm.armJoint(arm.dof() - 1).childLink : -1;
  for (std::size_t l = 0; l < arm.links.size(); ++l) {
    if (arm.links[l].collisions.empty()) continue;
    ArmBody body;
    body.name = arm.links[l].name;
    body.link = static_cast<int>(l);
    body.shape = makeShape(linkMesh(arm.links[l]), "link " + body.name);
    body.reach = linkReach(arm, body.link, body.shape.mesh.radius());
    body.gripper = wrist >= 0 && (body.link == wrist || isAncestor(arm, wrist, body.link));
    arm_.push_back(std::move(body));
  }
  if (arm_.size() > static_cast<std::size_t>(kMaxArmBodies)) {
    throw core::InputError({arm.source, 0}, "", std::to_string(arm_.size()) + " links have collision geometry; at most " +
                                                    std::to_string(kMaxArmBodies) + " are supported");
  }
  for (const auto& b : arm_)
    for (int a = 0; a < kMaxMotionAxes; ++a) axisReach_[a] = std::max(axisReach_[a], b.reach[a]);

  const auto addEnvironment = [&](std::string name, Mount mount, const core::Pose& mountMbody, const model::TriangleMesh& mesh) {
    EnvironmentBody e;
    e.name = std::move(name);
    e.mount = mount;
    e.mountMbody = mountMbody;
    e.shape = makeShape(mesh, e.name);
    environment_.push_back(std::move(e));
  };
  const core::Pose I = core::Pose::Identity();
  addEnvironment("panel", Mount::Panel, I, robot_->panelMesh);
  addEnvironment("valve", Mount::Valve, I, robot_->valveMesh);
  addEnvironment("hotstab_connector", Mount::HotStab, I, robot_->connectorMesh);
  addEnvironment("hotstab_socket", Mount::HotStab, I, robot_->socketMesh);
  addEnvironment("vehicle", Mount::Vehicle, I, robot_->vehicleMesh);
  for (std::size_t i = 0; i < robot_->obstacleMeshes.size(); ++i) {
    const model::ObstacleSpec& o = robot_->panel.obstacles[i];
    addEnvironment(o.name, Mount::Panel, o.pMx, robot_->obstacleMeshes[i]);
  }

  // Environment pairs first, the bodies nearest the tip first: they meet the panel most often.
  const std::vector<int> vehicleLinks = model::vehicleCollisionLinks(arm);
  const auto bodyOf = [&](int link) {
    for (int b = 0; b < static_cast<int>(arm_.size()); ++b)
      if (arm_[b].link == link) return b;
    return -1;
  };
  for (int a = static_cast<int>(arm_.size()) - 1; a >= 0; --a) {
    const bool mayTouchVehicle = std::find(vehicleLinks.begin(), vehicleLinks.end(), arm_[a].link) != vehicleLinks.end();
    for (int e = 0; e < static_cast<int>(environment_.size()); ++e) {
      if (!mayTouchVehicle && environment_[e].mount == Mount::Vehicle) continue;  // mounted in it
      pairs_.push_back({a, e, false});
    }
  }
  // Self pairs: model::selfCollisionCandidates, less those whose meshes touch at every sample.
  const std::vector<model::ArmSample> samples = model::allowedCollisionSamples(arm);
  for (const model::LinkPair& p : model::selfCollisionCandidates(arm)) {
    const int a = bodyOf(p.other), b = bodyOf(p.link);
    if (alwaysInContact(a, b, samples)) {
      alwaysTouching_.push_back(arm_[b].name + "–" + arm_[a].name);
      continue;
    }
    pairs_.push_back({b, a, true});
  }
}

bool CollisionModel::alwaysInContact(int a, int b, const std::vector<model::ArmSample>& samples) const {
  std::array<core::Pose, kMaxLinks> bMl;
  const fcl::CollisionRequestd request;
  for (const model::ArmSample& s : samples) {
    kinematics_.compute(s.q, s.jaw, bMl.data());
    fcl::CollisionResultd result;
    fcl::collide(arm_[a].shape.geometry.get(), bMl[arm_[a].link], arm_[b].shape.geometry.get(), bMl[arm_[b].link], request, result);
    if (!result.isCollision()) return false;
  }
  return true;
}

int CollisionModel::environmentIndex(const std::string& name) const {
  for (std::size_t e = 0; e < environment_.size(); ++e)
    if (environment_[e].name == name) return static_cast<int>(e);
  return -1;
}

std::string CollisionModel::pairName(const BodyPair& p) const {
  return arm_[p.arm].name + "–" + (p.self ? arm_[p.other].name : environment_[p.other].name);
}

}  // namespace panelsim::planning
