#include "core/data_dir.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

namespace panelsim::core {
namespace {

// The file of the binary (shared library or program) this function's code was loaded from.
std::optional<std::filesystem::path> thisBinary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&thisBinary), &info) == 0 || !info.dli_fname || !*info.dli_fname) return std::nullopt;
  std::error_code error;
  // dladdr names the main program as it was started, possibly relative: /proc/self/exe is exact.
  const std::filesystem::path named(info.dli_fname);
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && std::filesystem::equivalent(named, program, error)) return program;
  const auto path = std::filesystem::canonical(named, error);
  if (error) return std::nullopt;
  return path;
}

}  // namespace

std::optional<std::filesystem::path> installedDataDir(const std::filesystem::path& binary, const std::filesystem::path& relative) {
  const std::filesystem::path dir = (binary.parent_path() / relative).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_directory(dir / "worlds", error)) return std::nullopt;
  return dir;
}

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("PANELSIM_DATA_DIR"); env && *env) return env;
  if (const auto binary = thisBinary()) {
    // The install layout (cmake/Package.cmake): a shared library in <prefix>/<libdir>, a program
    // in <prefix>/bin, the data in <prefix>/share/panelsim.
    const bool shared = binary->filename().string().find(".so") != std::string::npos;
    if (const auto dir = installedDataDir(*binary, shared ? PANELSIM_LIB_TO_DATA : PANELSIM_BIN_TO_DATA)) return *dir;
  }
  return PANELSIM_SOURCE_DIR;
}

}  // namespace panelsim::core
