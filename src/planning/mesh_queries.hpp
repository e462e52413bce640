#pragma once
// Point queries on closed triangle meshes, for what FCL's surface BVHs do not answer: whether a
// point is inside a solid, and how deep. Brute force over the triangles: they run only when a
// contact is reported or a body's box lies wholly inside an obstacle's, never per validity check.
#include "model/mesh.hpp"

namespace panelsim::planning {

// Inside a closed mesh: a ray from the point crosses its surface an odd number of times.
bool insideMesh(const model::TriangleMesh& mesh, const core::Vec3& point);

// The distance from a point to the mesh's surface (its nearest triangle).
double distanceToSurface(const model::TriangleMesh& mesh, const core::Vec3& point);

// How deep `body` (its vertices mapped by otherMbody into the other mesh's frame) reaches into
// `other`: the largest surface distance of a body vertex inside it (0 when none is).
double deepestVertexInside(const model::TriangleMesh& body, const core::Pose& otherMbody, const model::TriangleMesh& other);

}  // namespace panelsim::planning
