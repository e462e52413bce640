#pragma once
// One triangle-mesh type for the whole project: physics builds its collision shapes from it,
// planning its FCL models, sensing its occluders. Vertices are in metres, in the frame of the body
// or link the mesh belongs to (the file's own units and placement are applied on load).
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/frames.hpp"

namespace panelsim::model {

struct TriangleMesh {
  std::string source;  // the file it came from, for messages
  std::vector<core::Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  Eigen::AlignedBox3d bounds() const;
  // Enclosed volume (m^3); meaningful for closed, outward-oriented meshes.
  double volume() const;
  // Largest distance of a vertex from the origin of the mesh frame (m).
  double radius() const;
  TriangleMesh transformed(const core::Pose& M) const;
};

// How a world or URDF refers to a mesh: the file, its units and its placement on the body.
struct MeshRef {
  std::filesystem::path file;
  double scale = 1.0;                            // file units to metres
  core::Pose origin = core::Pose::Identity();    // body M mesh
};

// A mesh for collisions needs far fewer; the limit keeps a hostile file from filling memory in
// the physics and planning layers that copy it.
constexpr std::size_t kMaxMeshTriangles = 1000000;

// Loads every mesh in the file (assimp; OBJ or STL, at most core::kMaxMeshBytes per file it
// opens, at most kMaxMeshTriangles, finite vertices) into one, in metres and in the body frame.
// Throws core::InputError naming the file and the reason when it cannot.
TriangleMesh loadMesh(const MeshRef& ref);

}  // namespace panelsim::model
