#include "trial/intervention.hpp"

namespace panelsim::trial {

Intervention runIntervention(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                             const InterventionOptions& options) {
  Intervention out;
  out.result.seed = seed;
  if (tasks.empty()) return out;
  Trial trial(world, tasks, seed, options);
  out.result = trial.run();
  out.timeseries = trial.timeseries();
  if (options.atEnd) options.atEnd(trial.simulation());
  return out;
}

}  // namespace panelsim::trial
