// The arm's path: URDF text (urdfdom) to the kinematic chain between the world's default base
// and tip links (seeds: worlds/robots/*.urdf). The input lies where the meshes it names are not
// found and missing meshes are warnings (MeshPolicy::Warn), so the time goes to urdfdom and the
// chain, not to assimp, which fuzz_mesh covers.
#include "fuzz_support.hpp"
#include "model/arm_model.hpp"

using namespace panelsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "no_meshes/worlds/robots/fuzz.urdf");
  fuzz::expectLocatedErrors([&] { model::loadArmModel(file, "kinematic_base", "end_effector", model::MeshPolicy::Warn); });
  return 0;
}
