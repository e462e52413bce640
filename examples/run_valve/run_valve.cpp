// Runs one valve trial on the shipped tank world (or the world file given) and prints its outcome.
#include <cstdio>

#include <panelsim/core/data_dir.hpp>
#include <panelsim/core/error.hpp>
#include <panelsim/trial/intervention.hpp>
#include <panelsim/model/world.hpp>

int main(int argc, char** argv) {
  using namespace panelsim;
  try {
    const auto data = core::dataDir();  // worlds/, meshes/, robots: the installed data
    const auto world = model::loadWorld(argc > 1 ? argv[1] : data / "worlds" / "tank.yaml", data);
    const auto trial = trial::runIntervention(world, {model::Task::Valve}, /*seed=*/1);
    for (const auto& phase : trial.result.phases)
      std::printf("%7.2f s  %-26s %s\n", phase.end, phase.name.c_str(), phase.ok ? "ok" : phase.reason.c_str());
    for (const auto& task : trial.result.tasks)
      std::printf("%s: %s after %.2f s%s%s\n", task.task.c_str(), task.success ? "success" : "failed", task.duration,
                  task.success ? "" : ": ", task.reason.c_str());
    std::printf("data: %s\n", data.c_str());
    return trial.result.success() ? 0 : 1;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "run_valve: %s\n", e.what());  // file:line: key: reason
    return 2;
  }
}
