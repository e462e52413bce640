// The mesh path: bytes as an OBJ or an STL file (the two formats the project documents) loaded
// through assimp into a TriangleMesh (seeds: meshes/*.obj, and STL copies scripts/fuzz.sh makes).
// An input that starts like an STL (binary: a header and a face count that fits the size; ASCII:
// "solid") is named .stl, anything else .obj.
#include <cstring>

#include "fuzz_support.hpp"
#include "model/mesh.hpp"

using namespace panelsim;

namespace {
bool looksLikeStl(const std::uint8_t* data, std::size_t size) {
  if (size >= 5 && std::memcmp(data, "solid", 5) == 0) return true;
  if (size < 84) return false;
  std::uint32_t faces = 0;
  std::memcpy(&faces, data + 80, sizeof faces);
  return 84 + 50ull * faces == size;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, looksLikeStl(data, size) ? "fuzz.stl" : "fuzz.obj");
  fuzz::expectLocatedErrors([&] { model::loadMesh({file}); });
  return 0;
}
