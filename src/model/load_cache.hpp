#pragma once
// The files a world is compiled from, parsed once: the arm from its URDF (with its links' meshes)
// and the scene's meshes. The study runner fills one in its own process by loading the base world
// before it forks the trials, so each trial's process compiles its world (its factors and
// deviations applied) from the parsed files instead of parsing them again with urdfdom and assimp
// (about a fifth of a valve trial's CPU time, most of it assimp). An entry is keyed by everything
// its load depends on (the file and the units, placement, links and mesh policy the world asks
// for), so a trial whose factors name another file, scale or tip link loads that one itself;
// deviations apply after loading (model/deviations.hpp) and never reach an entry. Files are read
// once per cache: a mesh edited while a study runs reaches none of its later trials.
// Safe to share between threads.
#include <array>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "model/arm_model.hpp"
#include "model/mesh.hpp"

namespace panelsim::model {

class LoadCache {
 public:
  // loadArmModel(urdf, baseLink, tipLink, policy), parsed on the first call; errors are not kept.
  ArmModel arm(const std::filesystem::path& urdf, const std::string& baseLink, const std::string& tipLink, MeshPolicy policy);
  // loadMesh(ref), loaded on the first call; errors are not kept.
  TriangleMesh mesh(const MeshRef& ref);
  // Files parsed so far (arms and meshes), for tests.
  std::size_t size() const;

 private:
  using ArmKey = std::tuple<std::string, std::string, std::string, MeshPolicy>;
  using MeshKey = std::tuple<std::string, double, std::array<double, 16>>;
  mutable std::mutex mutex_;
  std::map<ArmKey, ArmModel> arms_;
  std::map<MeshKey, TriangleMesh> meshes_;
};

}  // namespace panelsim::model
