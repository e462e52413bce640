#pragma once
// One whole trial of the intervention, run to its end: a Trial (trial.hpp) stepped through, as
// `panelsim run`, studies and panelsim.run do it.
#include <cstdint>
#include <memory>
#include <vector>

#include "model/world.hpp"
#include "trial/trial.hpp"

namespace panelsim::trial {

// A physics fault inside is a failure of the phase it happened in (its reason says so), and the
// trial ends there. No tasks: a result with the seed alone.
Intervention runIntervention(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                             const InterventionOptions& options = {});

}  // namespace panelsim::trial
