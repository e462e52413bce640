#pragma once
// One trial of the intervention: the world simulated from the trial seed, the robot running the
// procedures of the given tasks in order, and the referee's verdict on each.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "mission/trial_result.hpp"
#include "sim/timeseries.hpp"

namespace panelsim::mission {

struct InterventionOptions {
  double timeLimit = 600.0;  // s of simulated time for the whole trial
  bool record = false;       // keep the per-tick timeseries
  std::function<void(const PhaseRecord&)> onPhase;  // progress
};

struct Intervention {
  TrialResult result;
  std::vector<sim::TimeseriesRow> timeseries;  // when recorded
};

// Numerical trouble inside (a physics fault) throws std::runtime_error with its reason.
Intervention runIntervention(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                             const InterventionOptions& options = {});

}  // namespace panelsim::mission
