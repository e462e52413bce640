// The study reader: YAML text as results/<name>/study.yaml, read with every factor tried on its
// base world (seeds: results/*/study.yaml). The URDF and meshes those tries load come from one
// model::LoadCache kept across inputs, as `panelsim check` and the study runner keep one across a
// study's worlds: each input's time goes to the study and world readers, not to assimp parsing the
// same shipped meshes again (fuzz_mesh covers assimp). A load that fails is never cached, so a
// factor naming a broken file still reaches its reader; the cache starts afresh past kMaxEntries
// (each factor value of a mesh's scale or placement is an entry of its own).
#include <memory>

#include "fuzz_support.hpp"
#include "model/load_cache.hpp"
#include "study/study_spec.hpp"

using namespace panelsim;

namespace {
constexpr std::size_t kMaxEntries = 256;
std::unique_ptr<model::LoadCache> files = std::make_unique<model::LoadCache>();
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "results/fuzz/study.yaml");
  if (files->size() > kMaxEntries) files = std::make_unique<model::LoadCache>();
  fuzz::expectLocatedErrors([&] { study::loadStudy(file, fuzz::sourceDir(), files.get()); });
  return 0;
}
