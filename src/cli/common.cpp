#include "cli/common.hpp"

#include <cstdlib>

namespace panelsim::cli {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("PANELSIM_DATA_DIR"); env && *env) return env;
  return PANELSIM_SOURCE_DIR;
}

std::filesystem::path worldPath(const std::string& argument) {
  if (argument.empty()) return dataDir() / "worlds" / "tank.yaml";
  return argument;
}

}  // namespace panelsim::cli
