#include "physics/primitive_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace panelsim::physics {

std::optional<BoxFit> fitBox(const std::vector<core::Vec3>& points, double tolerance) {
  if (points.size() != 8) return std::nullopt;
  // From one corner, the other seven lie at a, b, c, a+b, a+c, b+c, a+b+c: the shortest is an
  // edge, the shortest orthogonal to it another, the shortest orthogonal to both the third.
  const core::Vec3 p0 = points[0];
  std::vector<int> order(7);
  std::iota(order.begin(), order.end(), 1);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return (points[i] - p0).squaredNorm() < (points[j] - p0).squaredNorm(); });
  std::vector<core::Vec3> edges;
  for (int i : order) {
    const core::Vec3 v = points[i] - p0;
    if (v.norm() <= tolerance) return std::nullopt;
    const bool orthogonal = std::all_of(edges.begin(), edges.end(), [&](const core::Vec3& e) { return std::abs(e.normalized().dot(v)) < tolerance; });
    if (orthogonal) edges.push_back(v);
    if (edges.size() == 3) break;
  }
  if (edges.size() < 3) return std::nullopt;
  // Every point one corner of p0 + {0,1}a + {0,1}b + {0,1}c, each corner once.
  unsigned seen = 0;
  for (const core::Vec3& p : points) {
    const core::Vec3 w = p - p0;
    core::Vec3 fitted = core::Vec3::Zero();
    unsigned corner = 0;
    for (int k = 0; k < 3; ++k) {
      const double along = edges[k].normalized().dot(w) / edges[k].norm();  // 0 or 1
      const int bit = along > 0.5 ? 1 : 0;
      corner |= static_cast<unsigned>(bit) << k;
      fitted += bit * edges[k];
    }
    if ((w - fitted).norm() > tolerance || (seen & (1u << corner))) return std::nullopt;
    seen |= 1u << corner;
  }
  core::Mat3 R;
  for (int k = 0; k < 3; ++k) R.col(k) = edges[k].normalized();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  BoxFit fit;
  fit.mMb = core::poseFromRt(R, p0 + 0.5 * (edges[0] + edges[1] + edges[2]));
  fit.halfExtents = 0.5 * core::Vec3(edges[0].norm(), edges[1].norm(), edges[2].norm());
  return fit;
}

namespace {

// The cylinder about axis d (unit), if the points make one.
std::optional<CylinderFit> cylinderAbout(const std::vector<core::Vec3>& points, const core::Vec3& d, double tolerance) {
  const core::Vec3 e1 = d.unitOrthogonal(), e2 = d.cross(e1);
  double zMin = INFINITY, zMax = -INFINITY;
  for (const core::Vec3& p : points) zMin = std::min(zMin, d.dot(p)), zMax = std::max(zMax, d.dot(p));
  if (zMax - zMin <= tolerance) return std::nullopt;
  // Each point on one of the two cap planes; each plane's centre (the mean of a regular polygon,
  // with or without its centre point).
  std::vector<int> plane(points.size());
  Eigen::Vector2d centre[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double z = d.dot(points[i]);
    if (std::abs(z - zMin) <= tolerance) {
      plane[i] = 0;
    } else if (std::abs(z - zMax) <= tolerance) {
      plane[i] = 1;
    } else {
      return std::nullopt;
    }
    centre[plane[i]] += Eigen::Vector2d(e1.dot(points[i]), e2.dot(points[i]));
    ++count[plane[i]];
  }
  if (count[0] < kMinCylinderSegments || count[1] < kMinCylinderSegments) return std::nullopt;
  centre[0] /= count[0];
  centre[1] /= count[1];
  if ((centre[0] - centre[1]).norm() > tolerance) return std::nullopt;
  const Eigen::Vector2d axis = 0.5 * (centre[0] + centre[1]);
  // The rim: every point but a cap centre at one radius, densely around both circles.
  double radius = 0.0;
  std::vector<Eigen::Vector2d> offset(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    offset[i] = Eigen::Vector2d(e1.dot(points[i]), e2.dot(points[i])) - axis;
    radius = std::max(radius, offset[i].norm());
  }
  std::vector<double> angles[2];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double rho = offset[i].norm();
    if (rho <= tolerance) continue;  // a cap centre
    if (std::abs(rho - radius) > tolerance) return std::nullopt;
    angles[plane[i]].push_back(std::atan2(offset[i].y(), offset[i].x()));
  }
  for (auto& a : angles) {
    if (static_cast<int>(a.size()) < kMinCylinderSegments) return std::nullopt;
    std::sort(a.begin(), a.end());
    double gap = a.front() + 2.0 * M_PI - a.back();
    for (std::size_t k = 1; k < a.size(); ++k) gap = std::max(gap, a[k] - a[k - 1]);
    if (gap > 2.0 * M_PI / kMinCylinderSegments + 1e-9) return std::nullopt;
  }
  core::Mat3 R;
  R << e1, e2, d;
  CylinderFit fit;
  fit.mMc = core::poseFromRt(R, axis.x() * e1 + axis.y() * e2 + 0.5 * (zMin + zMax) * d);
  fit.radius = radius;
  fit.halfLength = 0.5 * (zMax - zMin);
  return fit;
}

}  // namespace

std::optional<CylinderFit> fitCylinder(const std::vector<core::Vec3>& points, const std::vector<core::Vec3>& axes, double tolerance) {
  std::vector<core::Vec3> tried;
  for (const core::Vec3& candidate : axes) {
    if (candidate.norm() == 0.0) continue;
    const core::Vec3 d = candidate.normalized();
    if (std::any_of(tried.begin(), tried.end(), [&](const core::Vec3& t) { return std::abs(t.dot(d)) > 1.0 - 1e-9; })) continue;
    tried.push_back(d);
    if (auto fit = cylinderAbout(points, d, tolerance)) return fit;
  }
  return std::nullopt;
}

}  // namespace panelsim::physics
