#pragma once
// What one trial produced: the phases the robot went through, each task's outcome as the referee
// judged it from the truth, and the errors between where the end-effector really was and where
// the robot believed it was. Plain data: the study layer writes it, the CLI prints it.
#include <cstdint>
#include <string>
#include <vector>

#include "mission/object_belief.hpp"
#include "mission/phase_record.hpp"
#include "sim/referee.hpp"

namespace panelsim::trial {

using mission::PhaseRecord;
// End-effector errors at the waypoints, as the referee measured them from the truth.
using WaypointError = sim::WaypointError;

struct TaskOutcome {
  std::string task;
  bool success = false;
  std::string failedPhase;  // empty on success
  std::string reason;
  double duration = 0.0;    // s of simulated time
  double peakInsertionForce = 0.0;  // N, hot-stab: the socket's largest push back along its axis (sim::Verdict)
};

struct TrialResult {
  std::uint64_t seed = 0;
  std::vector<TaskOutcome> tasks;
  std::vector<PhaseRecord> phases;
  std::vector<WaypointError> waypointErrors;
  std::vector<sim::Contact> contacts;  // the arm contacts the referee saw begin
  std::vector<mission::ObjectBelief> objectBeliefs;  // where the robot believed each object was, in order
  double simulatedTime = 0.0;  // s
  bool success() const {
    for (const auto& t : tasks)
      if (!t.success) return false;
    return !tasks.empty();
  }
};

}  // namespace panelsim::trial
