#pragma once
// Size limits on the files a user hands to panelsim. Files from pull requests reach `panelsim
// check` in CI, so a 2 GB file must be a located error before anything reads it, not an
// out-of-memory kill. The limits are generous for real inputs and documented in DEVELOPERS.md.
#include <cstdint>
#include <filesystem>
#include <string>

namespace panelsim::core {

constexpr std::uintmax_t kMiB = 1024 * 1024;
constexpr std::uintmax_t kMaxYamlBytes = 4 * kMiB;         // world, study and planner-set files
constexpr std::uintmax_t kMaxUrdfBytes = 16 * kMiB;
constexpr std::uintmax_t kMaxMeshBytes = 64 * kMiB;         // any file assimp opens for a mesh
constexpr std::uintmax_t kMaxTrajectoryBytes = 64 * kMiB;

// Throws a located InputError when `file` is missing, a folder, or larger than `maxBytes`
// (`what` names the kind of file in the message: "a YAML file"); else returns its size.
std::uintmax_t checkInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, const std::string& what);

// The whole file as bytes, after checkInputFile.
std::string readInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, const std::string& what);

// "2 GiB", "4 MiB", "512 bytes": for the messages.
std::string formatBytes(std::uintmax_t bytes);

}  // namespace panelsim::core
