#pragma once
// Where panelsim's data lives: worlds/ (with robots/), meshes/, planners/, scripts/ (the plot
// scripts) and web/ (the replay page). The library finds it itself, so that a program, the CLI
// and the Python module built on it all read the same files.
#include <filesystem>
#include <optional>

namespace panelsim::core {

// The data folder, the first of:
//  1. $PANELSIM_DATA_DIR, when set and not empty (as given, not checked);
//  2. the installed data of the binary that holds this library: the folder `cmake --install`
//     wrote at <prefix>/share/panelsim, found relative to libpanelsim.so (or to the running
//     program when the library is linked statically into a program installed in <prefix>/bin),
//     so an install under any --prefix, moved or not, finds its own data;
//  3. the source tree the library was built from (a build that was never installed).
std::filesystem::path dataDir();

// Rule 2 alone, for one binary: the installed data folder that `relative` (a path from the
// binary's folder, as the install layout puts it) names, when it holds worlds/.
std::optional<std::filesystem::path> installedDataDir(const std::filesystem::path& binary, const std::filesystem::path& relative);

}  // namespace panelsim::core
