// The arm's path: URDF text (urdfdom) to the kinematic chain between the world's default base
// and tip links, with the meshes it names loaded through assimp (seeds: worlds/robots/*.urdf).
#include "fuzz_support.hpp"
#include "model/arm_model.hpp"

using namespace panelsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "worlds/robots/fuzz.urdf");
  fuzz::expectLocatedErrors([&] { model::loadArmModel(file, "kinematic_base", "end_effector", model::MeshPolicy::Require); });
  return 0;
}
