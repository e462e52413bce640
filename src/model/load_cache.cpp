#include "model/load_cache.hpp"

namespace panelsim::model {

ArmModel LoadCache::arm(const std::filesystem::path& urdf, const std::string& baseLink, const std::string& tipLink, MeshPolicy policy) {
  const ArmKey key{urdf.string(), baseLink, tipLink, policy};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = arms_.find(key); it != arms_.end()) return it->second;
  }
  ArmModel loaded = loadArmModel(urdf, baseLink, tipLink, policy);  // outside the lock: it may take long
  std::lock_guard<std::mutex> lock(mutex_);
  return arms_.emplace(key, std::move(loaded)).first->second;
}

TriangleMesh LoadCache::mesh(const MeshRef& ref) {
  MeshKey key{ref.file.string(), ref.scale, {}};
  const Eigen::Matrix4d& origin = ref.origin.matrix();
  std::copy(origin.data(), origin.data() + 16, std::get<2>(key).begin());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;
  }
  TriangleMesh loaded = loadMesh(ref);
  std::lock_guard<std::mutex> lock(mutex_);
  return meshes_.emplace(key, std::move(loaded)).first->second;
}

std::size_t LoadCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return arms_.size() + meshes_.size();
}

}  // namespace panelsim::model
