#include "planning/scene.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "planning/mesh_queries.hpp"

namespace panelsim::planning {

ScenePose ScenePose::fromWorld(const model::RobotModel& robot) {
  ScenePose s;
  const core::Pose bMw = robot.wMb().inverse();
  s.bMp = bMw * robot.panel.wMp;
  s.bMv = robot.bMo(model::Task::Valve);
  s.bMh = robot.bMo(model::Task::HotStab);
  s.bMa = robot.aMb.inverse();
  return s;
}

ScenePose ScenePose::fromObjectEstimate(const model::RobotModel& robot, model::Task task, const core::Pose& bMo) {
  return fromPanelEstimate(robot, bMo * robot.pMo(task).inverse());
}

ScenePose ScenePose::fromPanelEstimate(const model::RobotModel& robot, const core::Pose& bMp) {
  ScenePose s;
  s.bMp = bMp;
  s.bMv = s.bMp * robot.pMo(model::Task::Valve);
  s.bMh = s.bMp * robot.pMo(model::Task::HotStab);
  s.bMa = robot.aMb.inverse();
  return s;
}

Eigen::AlignedBox3d transformedBox(const Eigen::AlignedBox3d& local, const core::Pose& M) {
  const core::Vec3 centre = M * local.center();
  const core::Vec3 half = M.linear().cwiseAbs() * (0.5 * local.sizes());
  return Eigen::AlignedBox3d(centre - half, centre + half);
}

OrientedBox OrientedBox::of(const Eigen::AlignedBox3d& local, const core::Pose& M) {
  return {M.linear(), M * local.center(), 0.5 * local.sizes()};
}

bool overlap(const OrientedBox& a, const OrientedBox& b) {
  // Gottschalk's OBB test: b's axes in a's frame, then the 3 + 3 face axes and 9 edge products.
  const core::Mat3 R = a.R.transpose() * b.R;
  const core::Vec3 t = a.R.transpose() * (b.centre - a.centre);
  const core::Mat3 absR = R.cwiseAbs().array() + 1e-12;  // the epsilon guards parallel edges
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > a.half[i] + absR.row(i).dot(b.half)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > absR.col(j).dot(a.half) + b.half[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a.half[i1] * absR(i2, j) + a.half[i2] * absR(i1, j);
      const double rb = b.half[j1] * absR(i, j2) + b.half[j2] * absR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

Scene::Scene(std::shared_ptr<const CollisionModel> model, const ScenePose& pose)
    : model_(std::move(model)), pose_(pose), pairs_(model_->checkedPairs()) {
  for (const auto& e : model_->environment()) {
    const core::Pose* mount = &pose_.bMp;
    if (e.mount == Mount::Valve) mount = &pose_.bMv;
    if (e.mount == Mount::HotStab) mount = &pose_.bMh;
    if (e.mount == Mount::Vehicle) mount = &pose_.bMa;
    bMenv_.push_back(*mount * e.mountMbody);
    envBox_.push_back(transformedBox(e.shape.box, bMenv_.back()));
    envObb_.push_back(OrientedBox::of(e.shape.box, bMenv_.back()));
  }
  if (pairs_.size() > PairList{}.index.size()) throw core::InputError("too many collision pairs: " + std::to_string(pairs_.size()));
}

void Scene::allowGripperContact(const std::string& environmentBody) {
  const int e = model_->environmentIndex(environmentBody);
  if (e < 0) throw core::InputError("no environment body named '" + environmentBody + "'");
  pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                              [&](const BodyPair& p) { return !p.self && p.other == e && model_->armBodies()[p.arm].gripper; }),
               pairs_.end());
}

void Scene::armPoses(const model::JointVector& q, double jaw, ArmPoses& out) const {
  std::array<core::Pose, kMaxLinks> bMl;
  model_->kinematics().compute(q, jaw, bMl.data());
  const auto& bodies = model_->armBodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    out.bMl[b] = bMl[bodies[b].link];
    out.box[b] = transformedBox(bodies[b].shape.box, out.bMl[b]);
  }
}

const core::Pose& Scene::otherPose(const ArmPoses& poses, const BodyPair& p) const { return p.self ? poses.bMl[p.other] : bMenv_[p.other]; }

const Eigen::AlignedBox3d& Scene::otherBox(const ArmPoses& poses, const BodyPair& p) const {
  return p.self ? poses.box[p.other] : envBox_[p.other];
}

const CollisionShape& Scene::otherShape(const BodyPair& p) const {
  return p.self ? model_->armBodies()[p.other].shape : model_->environment()[p.other].shape;
}

bool Scene::boxesOverlap(const ArmPoses& poses, const BodyPair& p) const {
  if (!poses.box[p.arm].intersects(otherBox(poses, p))) return false;
  const auto& bodies = model_->armBodies();
  const OrientedBox a = OrientedBox::of(bodies[p.arm].shape.box, poses.bMl[p.arm]);
  return overlap(a, p.self ? OrientedBox::of(bodies[p.other].shape.box, poses.bMl[p.other]) : envObb_[p.other]);
}

void Scene::broadphase(const ArmPoses& poses, PairList& out) const {
  out.count = 0;
  for (std::size_t i = 0; i < pairs_.size(); ++i)
    if (boxesOverlap(poses, pairs_[i])) out.index[out.count++] = static_cast<std::uint16_t>(i);
}


// A body wholly inside a closed obstacle touches none of its triangles. Its box then lies inside
// the obstacle's box, which is rare, so the ray test runs only then.
bool Scene::insideClosedObstacle(const ArmPoses& poses, const BodyPair& p) const {
  if (p.self || !envBox_[p.other].contains(poses.box[p.arm])) return false;
  const auto& body = model_->armBodies()[p.arm].shape.mesh;
  const core::Vec3 point = bMenv_[p.other].inverse() * (poses.bMl[p.arm] * body.vertices.front());
  return insideMesh(model_->environment()[p.other].shape.mesh, point);
}

bool Scene::pairInContact(const ArmPoses& poses, const BodyPair& p) const {
  if (!boxesOverlap(poses, p)) return false;
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(model_->armBodies()[p.arm].shape.geometry.get(), poses.bMl[p.arm], otherShape(p).geometry.get(), otherPose(poses, p), request,
               result);
  return result.isCollision() || insideClosedObstacle(poses, p);
}

bool Scene::narrowphaseFree(const ArmPoses& poses, const PairList& candidates) const {
  const fcl::CollisionRequestd request;  // one contact, no contact details: a yes/no answer
  const auto& bodies = model_->armBodies();
  for (int k = 0; k < candidates.count; ++k) {
    const BodyPair& p = pairs_[candidates.index[k]];
    fcl::CollisionResultd result;
    fcl::collide(bodies[p.arm].shape.geometry.get(), poses.bMl[p.arm], otherShape(p).geometry.get(), otherPose(poses, p), request, result);
    if (result.isCollision() || insideClosedObstacle(poses, p)) return false;
  }
  return true;
}

bool Scene::isFree(const model::JointVector& q, double jaw) const {
  checks_.count.fetch_add(1, std::memory_order_relaxed);
  ArmPoses poses;
  armPoses(q, jaw, poses);
  PairList candidates;
  broadphase(poses, candidates);
  return narrowphaseFree(poses, candidates);
}

double Scene::pairBoxDistance(const ArmPoses& poses, const BodyPair& p) const {
  return poses.box[p.arm].exteriorDistance(otherBox(poses, p));
}

double Scene::pairDistance(const ArmPoses& poses, const BodyPair& p) const {
  if (pairInContact(poses, p)) return 0.0;
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double d = fcl::distance(model_->armBodies()[p.arm].shape.geometry.get(), poses.bMl[p.arm], otherShape(p).geometry.get(),
                                 otherPose(poses, p), request, result);
  return std::max(d, 0.0);
}

double Scene::penetrationDepth(const ArmPoses& poses, const BodyPair& p) const {
  const model::TriangleMesh& a = model_->armBodies()[p.arm].shape.mesh;
  const model::TriangleMesh& b = otherShape(p).mesh;
  const core::Pose bMa = otherPose(poses, p).inverse() * poses.bMl[p.arm];
  return std::max(deepestVertexInside(a, bMa, b), deepestVertexInside(b, bMa.inverse(), a));
}

std::optional<Contact> Scene::deepestContact(const model::JointVector& q, double jaw) const {
  ArmPoses poses;
  armPoses(q, jaw, poses);
  PairList candidates;
  broadphase(poses, candidates);
  std::optional<Contact> deepest;
  for (int k = 0; k < candidates.count; ++k) {
    const BodyPair& p = pairs_[candidates.index[k]];
    if (!pairInContact(poses, p)) continue;
    const double depth = penetrationDepth(poses, p);
    if (!deepest || depth > deepest->depth) deepest = Contact{p, model_->pairName(p), depth};
  }
  return deepest;
}

Clearance Scene::clearance(const model::JointVector& q, double jaw) const {
  ArmPoses poses;
  armPoses(q, jaw, poses);
  // Box distances are lower bounds: visit pairs nearest first, stop when no box can beat the best.
  std::vector<std::pair<double, int>> order;
  order.reserve(pairs_.size());
  for (std::size_t i = 0; i < pairs_.size(); ++i) order.emplace_back(pairBoxDistance(poses, pairs_[i]), static_cast<int>(i));
  std::sort(order.begin(), order.end());
  Clearance best{std::numeric_limits<double>::infinity(), ""};
  for (const auto& [bound, i] : order) {
    if (bound >= best.distance) break;
    const double d = pairDistance(poses, pairs_[i]);
    if (d < best.distance) best = {d, model_->pairName(pairs_[i])};
    if (best.distance <= 0.0) break;
  }
  return best;
}

}  // namespace panelsim::planning
