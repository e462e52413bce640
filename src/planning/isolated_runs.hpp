#pragma once
// The runs of one (problem, planner) in child processes (fork), as a study isolates its trials: a
// planner that crashes its process (a segfault, an abort) or hangs becomes a recorded run, and
// the comparison goes on. Internal to the planning layer.
//
// A child runs the runs from the first one not yet recorded, in order, and sends each through a
// pipe the moment it ends (run_wire.hpp). When the child dies by a signal, or exits before it has
// sent them all, the run it was in is recorded as crashed (planner_run.hpp's crashedRun: the time
// from that run's start until the end was seen, the exit status described, the signal) and a new
// child goes on with the next run. A child that sends nothing for `hangAfter` seconds is killed
// (SIGKILL) and its run recorded as crashed, "hung". An exception out of `runOne` is caught in
// the child and recorded as a crashed run too ("threw: ..."): a planner that throws has no result.
//
// The parent must hold no OmplSession when it calls this: the child would inherit its mutex locked.
#include <functional>
#include <vector>

#include "planning/planner_run.hpp"

namespace panelsim::planning {

using RunOne = std::function<PlannerRun(int run)>;  // called in the child
// Called in the parent as run `run` starts (finished null) and as it ends (crashed or not).
using RunEvent = std::function<void(int run, const PlannerRun* finished)>;

// Runs 0 .. count-1; returns them in order.
std::vector<PlannerRun> runIsolated(int count, const RunOne& runOne, double hangAfter, const RunEvent& event);

}  // namespace panelsim::planning
