// The study reader: YAML text as results/<name>/study.yaml, read with every factor tried on its
// base world (seeds: results/*/study.yaml).
#include "fuzz_support.hpp"
#include "study/study_spec.hpp"

using namespace panelsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "results/fuzz/study.yaml");
  fuzz::expectLocatedErrors([&] { study::loadStudy(file, fuzz::sourceDir()); });
  return 0;
}
