// The trajectory reader of `panelsim check --trajectory`: CSV text read against the ARM5E of
// worlds/robots/arm5e.urdf (seeds: paths that `panelsim plan` writes, made by scripts/fuzz.sh).
#include "fuzz_support.hpp"
#include "model/arm_model.hpp"
#include "planning/trajectory.hpp"

using namespace panelsim;

namespace {
const model::ArmModel& arm() {
  static const model::ArmModel a =
      model::loadArmModel(fuzz::sourceDir() / "worlds" / "robots" / "arm5e.urdf", "kinematic_base", "end_effector", model::MeshPolicy::Require);
  return a;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "fuzz.csv");
  fuzz::expectLocatedErrors([&] { planning::readTrajectory(file, arm(), 0.0); });
  return 0;
}
