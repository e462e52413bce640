#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace panelsim::fuzz {
namespace {

namespace fs = std::filesystem;

// Links every entry of `from` into the folder `to` (made if needed).
void linkEntries(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    const fs::path link = to / entry.path().filename();
    if (!fs::exists(fs::symlink_status(link))) fs::create_symlink(entry.path(), link);
  }
}

fs::path makeScratch() {
  const fs::path dir = fs::temp_directory_path() / ("panelsim_fuzz_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  linkEntries(sourceDir() / "worlds", dir / "worlds");
  fs::remove(dir / "worlds" / "robots");
  linkEntries(sourceDir() / "worlds" / "robots", dir / "worlds" / "robots");
  fs::create_directory_symlink(sourceDir() / "meshes", dir / "meshes");
  linkEntries(sourceDir() / "planners", dir / "planners");
  fs::create_directories(dir / "results" / "fuzz");
  fs::create_directories(dir / "no_meshes" / "worlds" / "robots");
  return dir;
}

}  // namespace

const fs::path& scratch() {
  static const fs::path dir = makeScratch();
  // Gone when the fuzzer exits normally; kept after a crash, beside the finding.
  static const bool cleanup = std::atexit([] {
    std::error_code ignored;
    fs::remove_all(scratch(), ignored);
  }) == 0;
  (void)cleanup;
  return dir;
}

fs::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& relative) {
  const fs::path file = scratch() / relative;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

}  // namespace panelsim::fuzz
