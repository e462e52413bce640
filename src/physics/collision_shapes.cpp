#include "physics/collision_shapes.hpp"

#include <algorithm>
#include <numeric>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>

#include "physics/bullet_convert.hpp"
#include "physics/primitive_fit.hpp"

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

namespace {

// A piece within this of a fitted primitive at every vertex is that primitive (the OBJ files carry
// 1 µm; the generator's rotated pieces are off by a few µm).
constexpr double kFitTolerance = 1e-5;  // m

// The mesh vertices of a component that are vertices of its convex hull. Bullet's hull computer
// works on an integer grid and returns its vertices rounded by ~10 µm: each is taken back to the
// mesh vertex it came from.
std::vector<core::Vec3> hullVertices(const model::TriangleMesh& mesh, const std::vector<int>& component) {
  std::vector<double> coords;
  for (int v : component) coords.insert(coords.end(), mesh.vertices[v].data(), mesh.vertices[v].data() + 3);
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(component.size()), 0.0, 0.0);
  std::vector<core::Vec3> out;
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const core::Vec3 h = toEigen(hull.vertices[i]);
    const auto nearest = std::min_element(component.begin(), component.end(), [&](int a, int b) {
      return (mesh.vertices[a] - h).squaredNorm() < (mesh.vertices[b] - h).squaredNorm();
    });
    out.push_back(mesh.vertices[*nearest]);
  }
  return out;
}

}  // namespace

void addMeshShapes(const model::TriangleMesh& mesh, const core::Pose& cMm, double margin, btCompoundShape& compound,
                   ShapeStore& store) {
  const std::vector<std::vector<int>> components = meshComponents(mesh);
  // The triangles' normals, per component: a cylinder's caps give its axis.
  std::vector<int> componentOf(mesh.vertices.size(), -1);
  for (std::size_t k = 0; k < components.size(); ++k)
    for (int v : components[k]) componentOf[v] = static_cast<int>(k);
  std::vector<std::vector<core::Vec3>> normals(components.size());
  for (const auto& t : mesh.triangles) {
    const core::Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    normals[componentOf[t[0]]].push_back((b - a).cross(c - a));
  }
  for (std::size_t k = 0; k < components.size(); ++k) {
    const std::vector<core::Vec3> points = hullVertices(mesh, components[k]);
    // Bullet's primitives keep their margin inside the given extents: pass them grown by the
    // margin so that, like the hull's, the surface lies a margin outside the piece.
    if (const auto box = fitBox(points, kFitTolerance)) {
      auto shape = std::make_unique<btBoxShape>(toBt(core::Vec3(box->halfExtents + core::Vec3::Constant(margin))));
      shape->setMargin(margin);
      compound.addChildShape(toBt(core::Pose(cMm * box->mMb)), store.add(std::move(shape)));
    } else if (const auto cylinder = fitCylinder(points, normals[k], kFitTolerance)) {
      const double r = cylinder->radius + margin;
      auto shape = std::make_unique<btCylinderShapeZ>(btVector3(r, r, cylinder->halfLength + margin));
      shape->setMargin(margin);
      compound.addChildShape(toBt(core::Pose(cMm * cylinder->mMc)), store.add(std::move(shape)));
    } else {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const core::Vec3& p : points) hull->addPoint(toBt(p), false);
      hull->recalcLocalAabb();
      hull->setMargin(margin);
      compound.addChildShape(toBt(cMm), store.add(std::move(hull)));
    }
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
