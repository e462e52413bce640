#include "physics/collision_shapes.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>

#include "physics/bullet_convert.hpp"
#include "physics/primitive_fit.hpp"

namespace panelsim::physics {

std::vector<MeshPiece> meshComponents(const model::TriangleMesh& mesh) {
  // Triangles are joined across shared edges: pieces that merely touch at a vertex (the
  // connector's cylinders share their cap centres, which the loader merges) stay apart.
  std::vector<int> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  std::map<std::pair<int, int>, int> edgeOwner;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      const auto [it, fresh] = edgeOwner.emplace(std::minmax(a, b), static_cast<int>(t));
      if (!fresh) parent[root(static_cast<int>(t))] = root(it->second);
    }
  }
  std::vector<int> index(mesh.triangles.size(), -1);
  std::vector<MeshPiece> pieces;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int r = root(static_cast<int>(t));
    if (index[r] < 0) {
      index[r] = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[index[r]].triangles.push_back(static_cast<int>(t));
  }
  for (MeshPiece& piece : pieces) {
    for (int t : piece.triangles) piece.vertices.insert(piece.vertices.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
    std::sort(piece.vertices.begin(), piece.vertices.end());
    piece.vertices.erase(std::unique(piece.vertices.begin(), piece.vertices.end()), piece.vertices.end());
  }
  return pieces;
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
  for (const MeshPiece& piece : meshComponents(mesh)) {
    const std::vector<core::Vec3> points = hullVertices(mesh, piece.vertices);
    // The triangles' normals: a cylinder's caps give its axis.
    std::vector<core::Vec3> normals;
    for (int t : piece.triangles) {
      const auto& v = mesh.triangles[t];
      normals.push_back((mesh.vertices[v[1]] - mesh.vertices[v[0]]).cross(mesh.vertices[v[2]] - mesh.vertices[v[0]]));
    }
    // Bullet's primitives keep their margin inside the given extents: pass them grown by the
    // margin so that, like the hull's, the surface lies a margin outside the piece.
    if (const auto box = fitBox(points, kFitTolerance)) {
      auto shape = std::make_unique<btBoxShape>(toBt(core::Vec3(box->halfExtents + core::Vec3::Constant(margin))));
      shape->setMargin(margin);
      compound.addChildShape(toBt(core::Pose(cMm * box->mMb)), store.add(std::move(shape)));
    } else if (const auto cylinder = fitCylinder(points, normals, kFitTolerance)) {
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
