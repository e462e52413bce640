// The trajectory reader of `panelsim check --trajectory`: CSV text read against the ARM5E of
// worlds/robots/arm5e.urdf (seeds: paths that `panelsim plan` writes, made by scripts/fuzz.sh).
// The reader needs the joints' names and limits only, so the arm is loaded once, without meshes.
#include "fuzz_support.hpp"
#include "model/arm_model.hpp"
#include "planning/trajectory.hpp"

using namespace panelsim;

namespace {
const model::ArmModel* arm = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto urdf = fuzz::scratch() / "no_meshes" / "worlds" / "robots" / "arm5e.urdf";
  std::filesystem::copy_file(fuzz::sourceDir() / "worlds" / "robots" / "arm5e.urdf", urdf, std::filesystem::copy_options::overwrite_existing);
  static const model::ArmModel a = model::loadArmModel(urdf, "kinematic_base", "end_effector", model::MeshPolicy::Warn);
  arm = &a;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "fuzz.csv");
  fuzz::expectLocatedErrors([&] { planning::readTrajectory(file, *arm, 0.0); });
  return 0;
}
