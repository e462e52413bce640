#pragma once
// What the subcommands share: where the project's data lives and how a world argument is found.
#include <filesystem>
#include <string>

namespace panelsim::cli {

// The folder holding worlds/, meshes/ and planners/: $PANELSIM_DATA_DIR, else the source tree
// the binary was built from.
std::filesystem::path dataDir();

// A world argument: a path as given, or, when empty, the default world worlds/tank.yaml.
std::filesystem::path worldPath(const std::string& argument);

}  // namespace panelsim::cli
