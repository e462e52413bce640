#pragma once
// Collision shapes and mass properties from the project's triangle meshes.
//
// Shapes: each closed piece of a mesh (the generator writes every box and cylinder as its own;
// pieces are joined by shared edges, not by a shared vertex such as the cap centre two stacked
// cylinders have in common) becomes one convex piece, the convex hull of its vertices, and a body's pieces
// are gathered in a compound. A piece whose hull is a box or a cylinder becomes that Bullet
// primitive (primitive_fit.hpp says how they are recognised and how close a cylinder is); any
// other stays a btConvexHullShape. Primitives collide far faster: box–box in closed form, and a
// cylinder's support point in O(1) instead of a loop over its 40–50 hull vertices in every GJK
// iteration. So a shape is a union of convex pieces, which is exact for the project's meshes
// except the socket's tube, whose hull is a solid cylinder (the connector never touches its
// inside: in the socket it runs on its prismatic joint, see hotstab.hpp). Every piece has the
// world's small collision margin (Bullet's 4 cm default would swallow the 14 mm valve bar); the
// margin inflates the pieces by that much.
#include <memory>
#include <vector>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include "core/frames.hpp"
#include "model/mesh.hpp"

namespace panelsim::physics {

// Owns the shapes a world creates (Bullet's bodies hold raw pointers to them).
class ShapeStore {
 public:
  template <class Shape>
  Shape* add(std::unique_ptr<Shape> shape) {
    Shape* raw = shape.get();
    shapes_.push_back(std::move(shape));
    return raw;
  }

 private:
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
};

// The closed pieces of a mesh: its triangles connected across shared edges, with their vertices.
struct MeshPiece {
  std::vector<int> triangles;
  std::vector<int> vertices;  // sorted
};
std::vector<MeshPiece> meshComponents(const model::TriangleMesh& mesh);

// Adds one convex piece per component of `mesh` (vertices in frame m) to `compound` (frame c),
// placed by cMm: a box, a cylinder or a hull.
void addMeshShapes(const model::TriangleMesh& mesh, const core::Pose& cMm, double margin, btCompoundShape& compound,
                  ShapeStore& store);

// Mass properties of a closed mesh of uniform density.
struct MassProperties {
  double mass = 0.0;
  core::Vec3 com = core::Vec3::Zero();        // mesh frame
  core::Mat3 inertia = core::Mat3::Zero();    // about the com, mesh frame axes
};
MassProperties meshMassProperties(const model::TriangleMesh& mesh, double mass);

// Both inertias expressed about their common centre of mass, in the same frame.
MassProperties combine(const MassProperties& a, const MassProperties& b);

// The principal frame of an inertia: a pose at the com (in the frame the properties are written
// in) whose axes diagonalise the inertia, and the diagonal. Bullet wants bodies in that frame.
struct PrincipalInertia {
  core::Pose frame = core::Pose::Identity();
  core::Vec3 diagonal = core::Vec3::Zero();
};
PrincipalInertia principalInertia(const MassProperties& p);

}  // namespace panelsim::physics
