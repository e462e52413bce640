#include "study/intervention_trial.hpp"

#include "trial/intervention.hpp"

namespace panelsim::study {

TrialFunction interventionTrial() {
  return [](std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed, double limit) {
    trial::InterventionOptions options;
    options.timeLimit = limit;
    return trial::runIntervention(std::move(world), tasks, seed, options).result;
  };
}

}  // namespace panelsim::study
