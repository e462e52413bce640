#include "planning/mesh_queries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace panelsim::planning {
namespace {

// Möller–Trumbore: does the ray from `origin` along `dir` cross the triangle (a, b, c) ahead of it?
bool rayHitsTriangle(const core::Vec3& origin, const core::Vec3& dir, const core::Vec3& a, const core::Vec3& b, const core::Vec3& c) {
  const core::Vec3 e1 = b - a, e2 = c - a;
  const core::Vec3 h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-15) return false;
  const core::Vec3 s = origin - a;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const core::Vec3 qv = s.cross(e1);
  const double v = dir.dot(qv) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(qv) / det > 0.0;
}

// The closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
core::Vec3 closestOnTriangle(const core::Vec3& p, const core::Vec3& a, const core::Vec3& b, const core::Vec3& c) {
  const core::Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const core::Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const core::Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

bool insideMesh(const model::TriangleMesh& mesh, const core::Vec3& point) {
  // The direction is skewed so that it does not run along the edges and faces of the project's
  // axis-aligned shapes.
  const core::Vec3 dir = core::Vec3(0.5773, 0.5791, 0.5756).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles)
    crossings += rayHitsTriangle(point, dir, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) ? 1 : 0;
  return crossings % 2 == 1;
}

double distanceToSurface(const model::TriangleMesh& mesh, const core::Vec3& point) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(best, (closestOnTriangle(point, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) - point).squaredNorm());
  return std::sqrt(best);
}

double deepestVertexInside(const model::TriangleMesh& body, const core::Pose& otherMbody, const model::TriangleMesh& other) {
  const Eigen::AlignedBox3d box = other.bounds();
  double deepest = 0.0;
  for (const auto& v : body.vertices) {
    const core::Vec3 p = otherMbody * v;
    if (box.contains(p) && insideMesh(other, p)) deepest = std::max(deepest, distanceToSurface(other, p));
  }
  return deepest;
}

}  // namespace panelsim::planning
