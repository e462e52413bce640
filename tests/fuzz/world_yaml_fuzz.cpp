// The world reader: YAML text as a world file, read into a WorldSpec with every check the reader
// makes (scripts/fuzz.sh seeds it with worlds/*.yaml and a dictionary of the keys of
// worlds/README.md). Loading the arm and the meshes it names has fuzz targets of its own.
#include "fuzz_support.hpp"
#include "model/world.hpp"

using namespace panelsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "worlds/fuzz.yaml");
  fuzz::expectLocatedErrors([&] { model::readWorldFile(file, fuzz::sourceDir()); });
  return 0;
}
