#pragma once
// What the libFuzzer targets share (scripts/fuzz.sh builds and runs them). Each target writes its
// input where the project's own files live and reads it with the real reader: bad input must end
// as a core::InputError, and anything else that escapes (another exception, a crash, a sanitizer
// report, a hang, memory past libFuzzer's limit) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace panelsim::fuzz {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

// A scratch folder of this process laid out like the source tree (worlds/, worlds/robots/,
// meshes/, planners/, results/fuzz/; and no_meshes/worlds/robots/, where ../../meshes is absent),
// with the shipped files linked in, so that the relative paths an input names resolve as they
// do for the shipped files.
const std::filesystem::path& scratch();

// Writes the input to scratch()/relative and returns that path.
std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& relative);

// Runs `read`; a core::InputError is the expected end of bad input, anything else aborts.
template <class F>
void expectLocatedErrors(F&& read) {
  try {
    read();
  } catch (const core::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception other than a located input error escaped: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-standard exception escaped\n");
    std::abort();
  }
}

}  // namespace panelsim::fuzz
