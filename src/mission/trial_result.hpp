#pragma once
// What one trial produced: the phases the robot went through, each task's outcome as the referee
// judged it from the truth, and the errors between where the end-effector really was and where
// the robot believed it was. Plain data: the study layer writes it, the CLI prints it.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/referee.hpp"

namespace panelsim::mission {

struct PhaseRecord {
  std::string task;   // "valve" or "hotstab"
  std::string name;   // the paper's step: "reach_pre_manipulation", "turn_right", ...
  double start = 0.0; // s of simulated time
  double end = 0.0;
  bool ok = true;
  std::string reason;  // why it failed, when it did
};

// End-effector errors at the waypoints, as the referee measured them from the truth.
using WaypointError = sim::WaypointError;

struct TaskOutcome {
  std::string task;
  bool success = false;
  std::string failedPhase;  // empty on success
  std::string reason;
  double duration = 0.0;    // s of simulated time
};

struct TrialResult {
  std::uint64_t seed = 0;
  std::vector<TaskOutcome> tasks;
  std::vector<PhaseRecord> phases;
  std::vector<WaypointError> waypointErrors;
  std::vector<sim::Contact> contacts;  // the arm contacts the referee saw begin
  double simulatedTime = 0.0;  // s
  bool success() const {
    for (const auto& t : tasks)
      if (!t.success) return false;
    return !tasks.empty();
  }
};

}  // namespace panelsim::mission
