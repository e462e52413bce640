#include "model/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"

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

namespace {
// A file that starts with a Unicode byte-order mark: assimp 5.2 (Debian's 5.2.5) converts such a
// text file in place before any importer parses it (BaseImporter::ConvertToUTF8, which the STL
// importer runs on binary files too), and that conversion writes and reads past its buffer, as
// reported upstream (assimp#6027, #6780, #6877). A precaution, not a fuzzing finding: the
// fuzz_mesh crash first put down to it was the one withoutMaterialLibraries avoids. OBJ and STL
// files are ASCII or binary, so the marks are refused: the UTF-8 one, UTF-16's either way (which
// UTF-32's begin with too) and UTF-32 big-endian's.
void refuseByteOrderMark(std::string_view start, const std::string& name) {
  const auto starts = [&](std::initializer_list<unsigned char> mark) {
    return start.size() >= mark.size() &&
           std::equal(mark.begin(), mark.end(), start.begin(), [](unsigned char m, char c) { return m == static_cast<unsigned char>(c); });
  };
  if (starts({0xEF, 0xBB, 0xBF}) || starts({0xFF, 0xFE}) || starts({0xFE, 0xFF}) || starts({0x00, 0x00, 0xFE, 0xFF})) {
    throw core::InputError({name, 0}, "", "starts with a Unicode byte-order mark, which assimp 5.2 mishandles (save it as plain ASCII or binary)");
  }
}

void refuseByteOrderMark(const std::filesystem::path& file) {
  char head[4] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(head, sizeof head);
  refuseByteOrderMark(std::string_view(head, static_cast<std::size_t>(in.gcount())), file.string());
}

// Every file assimp opens for a mesh (an STL; an OBJ it reads from memory, withoutMaterialLibraries)
// is measured first: one over core::kMaxMeshBytes, or a device, is refused before assimp reads a
// byte of it, and so is one with a byte-order mark.
class SizeLimitedIOSystem : public Assimp::DefaultIOSystem {
 public:
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    std::error_code ec;
    if (std::filesystem::exists(file, ec) || ec) {  // ec: a name the system refuses, which checkInputFile reports
      try {
        core::checkInputFile(file, core::kMaxMeshBytes, "a mesh file");
        refuseByteOrderMark(file);
      } catch (const core::InputError& e) {
        if (refused.empty()) refused = e.what();
        return nullptr;
      }
    }
    return DefaultIOSystem::Open(file, mode);
  }
  std::string refused;  // the first file refused, as a located message
};

// assimp triangulates a polygon in time that grows with the square of its vertices (an OBJ face
// of 2 million vertices, a 4 MB file, ran for minutes); collision meshes are triangles and quads.
constexpr std::size_t kMaxFaceVertices = 1000;

std::string tooManyTriangles(std::size_t n, const char* what) {
  return "has " + std::to_string(n) + " " + what + ", more than the " + std::to_string(kMaxMeshTriangles) + " a mesh may have";
}

// assimp builds every face, line and point of an OBJ before it returns (64 MiB of "f 1 2 3" took
// it 2.5 GB and 86 s), so the triangle count of loadMesh would come too late for them: an OBJ is
// counted first, as assimp will build it (a face of k vertices is k - 2 triangles, a line of k is
// k - 1 segments, a point list k points), and refused past the limits. A line ending in a
// backslash goes on on the next one, as for assimp. Every word after the keyword counts (a
// comment after a face too): the count may only exceed what assimp builds.
void checkObjPrimitives(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::size_t triangles = 0, others = 0;
  int lineNumber = 0;
  std::string line, more;
  while (std::getline(in, line)) {
    const int first = ++lineNumber;
    while (!line.empty() && line.back() == '\\' && std::getline(in, more)) {
      line.back() = ' ';
      line += more;
      ++lineNumber;
    }
    std::string kind;
    std::size_t k = 0;  // the words after the keyword
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i == start) break;
      if (kind.empty()) kind = line.substr(start, i - start);
      else ++k;
    }
    // assimp takes a line for a face, a line or points by its first letter alone.
    const char type = kind.empty() ? ' ' : kind[0];
    if (type != 'f' && type != 'l' && type != 'p') continue;
    if (type == 'f' && k > kMaxFaceVertices) {
      throw core::InputError({name, first}, "", "a face of " + std::to_string(k) + " vertices, more than the " + std::to_string(kMaxFaceVertices) +
                                                    " a face may have");
    }
    if (type == 'f') triangles += k >= 3 ? k - 2 : 0;
    else others += type == 'l' ? (k >= 1 ? k - 1 : 0) : k;
    if (triangles > kMaxMeshTriangles) throw core::InputError({name, 0}, "", tooManyTriangles(triangles, "triangles"));
    if (triangles + others > kMaxMeshTriangles) {
      throw core::InputError({name, 0}, "", tooManyTriangles(triangles + others, "triangles, line segments and points"));
    }
  }
}

// A collision mesh needs no materials, and assimp 5.2's OBJ importer crashes on some `mtllib`
// lines (a read past its buffer on "mtllib a /abcde://", a write through a bad pointer on one after
// NUL bytes mid-line, which its parser takes for a line's start; both found by fuzz_mesh), so
// assimp never sees the keyword: from every `mtllib`, wherever it stands, to the end of its line
// (and over the lines a trailing backslash joins to it) the text becomes a comment, keeping the
// line numbers. assimp reads the OBJ from memory then, and so opens no other file for it.
std::string withoutMaterialLibraries(std::string text) {
  const std::string keyword = "mtllib";
  // The text as assimp's parser reads it, with its line continuations (a backslash before a line's
  // end) taken out, so that a keyword split across them ("mtlli\\", "b ...") is found too.
  std::string joinedText;
  std::vector<std::size_t> original;  // where each of joinedText's characters is in text
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\n') { ++i; continue; }
    if (text[i] == '\\' && i + 2 < text.size() && text[i + 1] == '\r' && text[i + 2] == '\n') { i += 2; continue; }
    joinedText.push_back(text[i]);
    original.push_back(i);
  }
  // From the keyword to its logical line's end: the backslashes and line ends that join it stay, so
  // assimp joins blank lines onto a comment.
  for (std::size_t hit = joinedText.find(keyword); hit != std::string::npos; hit = joinedText.find(keyword, hit + 1)) {
    text[original[hit]] = '#';
    for (std::size_t k = hit + 1; k < joinedText.size() && joinedText[k] != '\n'; ++k) text[original[k]] = ' ';
  }
  return text;
}

}  // namespace

TriangleMesh loadMesh(const MeshRef& ref) {
  const std::string name = ref.file.string();
  core::checkInputFile(ref.file, core::kMaxMeshBytes, "a mesh file");
  std::string extension = ref.file.extension().string();
  for (auto& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  // The formats the project documents and fuzzes; assimp's other importers stay out of reach of
  // files from pull requests.
  if (extension != ".obj" && extension != ".stl") {
    throw core::InputError({name, 0}, "", "unsupported mesh format '" + extension + "' (panelsim reads OBJ and STL)");
  }
  Assimp::Importer importer;
  auto* io = new SizeLimitedIOSystem;
  importer.SetIOHandler(io);  // the importer owns it
  // Keep the file's vertices as they are (no smoothing, no merging across materials): the mesh is
  // geometry for collisions, not for rendering. Validation rejects indices past the vertices.
  const unsigned steps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  if (extension == ".obj") {
    // Read once; counted, checked and cleaned in memory.
    std::string text = core::readInputFile(ref.file, core::kMaxMeshBytes, "a mesh file");
    checkObjPrimitives(text, name);
    refuseByteOrderMark(text, name);
    const std::string obj = withoutMaterialLibraries(std::move(text));
    scene = importer.ReadFileFromMemory(obj.data(), obj.size(), steps, "obj");
  } else {
    scene = importer.ReadFile(name, steps);
  }
  if (!io->refused.empty()) throw core::InputError(io->refused);
  if (!scene || !scene->mRootNode) throw core::InputError({name, 0}, "", std::string("assimp cannot load it: ") + importer.GetErrorString());
  std::size_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) triangles += scene->mMeshes[i]->mNumFaces;
  if (triangles > kMaxMeshTriangles) {
    throw core::InputError({name, 0}, "", tooManyTriangles(triangles, "triangles"));
  }

  TriangleMesh mesh;
  mesh.source = name;
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 M = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      const int base = static_cast<int>(mesh.vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = M * m->mVertices[v];
        const core::Vec3 vertex = ref.origin * (ref.scale * core::Vec3(p.x, p.y, p.z));
        if (!vertex.allFinite()) throw core::InputError({name, 0}, "", "vertex " + std::to_string(mesh.vertices.size() + 1) + " is not a finite point");
        mesh.vertices.push_back(vertex);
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
