#include "model/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <functional>

#include "core/error.hpp"

namespace panelsim::model {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::volume() const {
  double sixTimes = 0.0;
  for (const auto& t : triangles) sixTimes += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  return sixTimes / 6.0;
}

double TriangleMesh::radius() const {
  double r = 0.0;
  for (const auto& v : vertices) r = std::max(r, v.norm());
  return r;
}

TriangleMesh TriangleMesh::transformed(const core::Pose& M) const {
  TriangleMesh out = *this;
  for (auto& v : out.vertices) v = M * v;
  return out;
}

TriangleMesh loadMesh(const MeshRef& ref) {
  const std::string name = ref.file.string();
  if (!std::filesystem::exists(ref.file)) throw core::InputError({name, 0}, "", "mesh file not found");
  Assimp::Importer importer;
  std::string extension = ref.file.extension().string();
  for (auto& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (!importer.IsExtensionSupported(extension)) {
    throw core::InputError({name, 0}, "", "unsupported mesh format '" + extension + "' (assimp cannot read it; use OBJ or STL)");
  }
  // Keep the file's vertices as they are (no smoothing, no merging across materials): the mesh is
  // geometry for collisions, not for rendering.
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw core::InputError({name, 0}, "", std::string("assimp cannot load it: ") + importer.GetErrorString());

  TriangleMesh mesh;
  mesh.source = name;
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 M = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      const int base = static_cast<int>(mesh.vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = M * m->mVertices[v];
        mesh.vertices.push_back(ref.origin * (ref.scale * core::Vec3(p.x, p.y, p.z)));
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (m->mFaces[f].mNumIndices != 3) continue;  // points and lines carry no surface
        const unsigned* idx = m->mFaces[f].mIndices;
        mesh.triangles.push_back({base + static_cast<int>(idx[0]), base + static_cast<int>(idx[1]), base + static_cast<int>(idx[2])});
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], M);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (mesh.triangles.empty()) throw core::InputError({name, 0}, "", "mesh has no triangles");
  return mesh;
}

}  // namespace panelsim::model
