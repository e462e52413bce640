#pragma once
// Recovering the boxes and cylinders that scripts/make_models.py builds the meshes from, so that
// Bullet collides primitives (box-box in closed form, an O(1) support function for a cylinder)
// instead of GJK over 40–50-vertex hulls.
//
// Each test is on the vertices of one convex piece's hull (collision_shapes.hpp):
//  - a box: exactly 8 vertices at p0 + {0,1}a + {0,1}b + {0,1}c with a, b, c orthogonal;
//  - a cylinder: every vertex in one of two planes normal to an axis, each plane's vertices on a
//    circle (the cap centre may be there too) about one common axis, with at least
//    kMinCylinderSegments rim points and no angular gap wider than 2π / kMinCylinderSegments.
//    The fitted cylinder is the circle the polygon is inscribed in: it lies outside the mesh's
//    flats by at most r (1 − cos(π/n)) (0.09 mm for the valve's 20-sided 7 mm bar, 0.55 mm for
//    the 24-sided 65 mm slew housing; < 2% of r by the gap rule).
// Every vertex must fit within `tolerance` (m), so anything else stays a hull.
#include <optional>
#include <vector>

#include "core/frames.hpp"

namespace panelsim::physics {

constexpr int kMinCylinderSegments = 16;

struct BoxFit {
  core::Pose mMb = core::Pose::Identity();  // the box's centre and axes in the mesh frame
  core::Vec3 halfExtents = core::Vec3::Zero();
};

struct CylinderFit {
  core::Pose mMc = core::Pose::Identity();  // centre, z along the axis, in the mesh frame
  double radius = 0.0;
  double halfLength = 0.0;
};

std::optional<BoxFit> fitBox(const std::vector<core::Vec3>& points, double tolerance);

// `axes`: candidate axis directions (unit or not, either sign; e.g. the normals of the piece's
// triangles, among which the caps' are).
std::optional<CylinderFit> fitCylinder(const std::vector<core::Vec3>& points, const std::vector<core::Vec3>& axes, double tolerance);

}  // namespace panelsim::physics
