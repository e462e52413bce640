#include "world_handle.hpp"

#include "core/data_dir.hpp"

namespace panelsim::python {

WorldHandle loadWorld(const std::filesystem::path& file, const std::vector<model::Override>& overrides) {
  const std::filesystem::path data = core::dataDir();
  std::filesystem::path path = file.empty() ? data / "worlds" / "tank.yaml" : file;
  std::error_code error;
  if (path.is_relative() && !std::filesystem::exists(path, error) && std::filesystem::exists(data / path, error)) path = data / path;
  return {path, overrides, model::loadWorld(path, data, overrides)};
}

WorldHandle withOverrides(const WorldHandle& world, const std::vector<model::Override>& extra) {
  if (extra.empty()) return world;
  std::vector<model::Override> all = world.overrides;
  all.insert(all.end(), extra.begin(), extra.end());
  return loadWorld(world.file, all);
}

}  // namespace panelsim::python
