#include "physics/collision_shapes.hpp"

#include <numeric>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <Eigen/Eigenvalues>

#include "physics/bullet_convert.hpp"

namespace panelsim::physics {

std::vector<std::vector<int>> meshComponents(const model::TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::vector<int> index(mesh.vertices.size(), -1);
  std::vector<std::vector<int>> components;
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[v] = true;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v]) continue;  // a stray vertex carries no surface
    const int r = root(static_cast<int>(v));
    if (index[r] < 0) {
      index[r] = static_cast<int>(components.size());
      components.emplace_back();
    }
    components[index[r]].push_back(static_cast<int>(v));
  }
  return components;
}

void addMeshHulls(const model::TriangleMesh& mesh, const core::Pose& cMm, double margin, btCompoundShape& compound,
                  ShapeStore& store) {
  for (const auto& component : meshComponents(mesh)) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (int v : component) hull->addPoint(toBt(core::Vec3(mesh.vertices[v])), false);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    hull->setMargin(margin);
    compound.addChildShape(toBt(cMm), store.add(std::move(hull)));
  }
}

MassProperties meshMassProperties(const model::TriangleMesh& mesh, double mass) {
  // Signed tetrahedra from the origin to each triangle (closed, outward-oriented mesh).
  double volume = 0.0;
  core::Vec3 first = core::Vec3::Zero();
  core::Mat3 second = core::Mat3::Zero();  // ∫ x xᵀ dV
  for (const auto& t : mesh.triangles) {
    const core::Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double det = a.dot(b.cross(c));
    volume += det / 6.0;
    first += det * (a + b + c) / 24.0;
    second += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + (a + b + c) * (a + b + c).transpose());
  }
  MassProperties p;
  p.mass = mass;
  p.com = first / volume;
  const core::Mat3 covariance = mass / volume * second - mass * p.com * p.com.transpose();
  p.inertia = covariance.trace() * core::Mat3::Identity() - covariance;
  return p;
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties p;
  p.mass = a.mass + b.mass;
  if (p.mass <= 0.0) return p;
  p.com = (a.mass * a.com + b.mass * b.com) / p.mass;
  const auto shifted = [&](const MassProperties& x) {  // parallel axis theorem
    const core::Vec3 d = x.com - p.com;
    return core::Mat3(x.inertia + x.mass * (d.squaredNorm() * core::Mat3::Identity() - d * d.transpose()));
  };
  p.inertia = shifted(a) + shifted(b);
  return p;
}

PrincipalInertia principalInertia(const MassProperties& p) {
  Eigen::SelfAdjointEigenSolver<core::Mat3> eigen(p.inertia);
  core::Mat3 R = eigen.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  PrincipalInertia out;
  out.frame = core::poseFromRt(R, p.com);
  out.diagonal = eigen.eigenvalues();
  return out;
}

}  // namespace panelsim::physics
