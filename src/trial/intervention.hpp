#pragma once
// One trial of the intervention: the world's truth simulated from the trial seed (sim), the robot
// running the procedures of the given tasks in order on its own model of the world (mission), and
// the referee's verdict on each. The one place where the truth and the robot meet: it hands the
// robot world.robot and a RobotPort, nothing else.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "model/world.hpp"
#include "trial/trial_result.hpp"
#include "sim/timeseries.hpp"

namespace panelsim::sim {
class Simulation;
}

namespace panelsim::trial {

struct InterventionOptions {
  double timeLimit = 600.0;  // s of simulated time for the whole trial
  bool record = false;       // keep the per-tick timeseries
  std::function<void(const mission::PhaseRecord&)> onPhase;  // progress
  // The harness's look at the world as the trial ends (`panelsim render --at` renders it).
  std::function<void(const sim::Simulation&)> atEnd;
};

struct Intervention {
  TrialResult result;
  std::vector<sim::TimeseriesRow> timeseries;  // when recorded
};

// A physics fault inside is a failure of the phase it happened in (its reason says so), and the
// trial ends there.
Intervention runIntervention(std::shared_ptr<const model::World> world, const std::vector<model::Task>& tasks, std::uint64_t seed,
                             const InterventionOptions& options = {});

}  // namespace panelsim::trial
