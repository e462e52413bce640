#pragma once
// A planner's progress properties (best cost, iterations, graph size: the curves Planner Arena
// plots) sampled without a race. Internal to the planning layer.
//
// ompl::tools::Benchmark reads them from a thread of its own while the planner runs, with no
// synchronisation, and BIT* crashed on it (issue 17: its graph read while its own thread rebuilt
// it). Here they are read on the planning thread itself, from inside the termination condition,
// which a planner evaluates between its iterations, when its data is consistent:
//  - every `period` seconds of the solve, the first `period` after it starts, and once more after
//    solve() returns (the final state, sample times strictly increasing);
//  - only when the condition is evaluated on the thread that called solve(). PRM and PRM* check
//    for a solution in a thread of their own inside solve(), which also evaluates the condition;
//    from the first time any other thread evaluates it, the planner has a thread that may write
//    what the properties read, so sampling stops for the run (no planner list: the rule is
//    generic). A sample in progress finishes before that other thread's evaluation returns. What
//    the rule cannot see is a helper thread that writes before it first evaluates the condition;
//    OMPL 1.5's PRM evaluates it first thing. The final sample, with the threads joined, lands
//    in any case: PRM and PRM* have their end state and no curve.
// The condition also stops the solve after `maxTime` seconds or when the process uses more than
// `maxMemoryBytes` (checked every `period`), as Benchmark's does.
#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

namespace panelsim::planning {

struct SampledSolve {
  ompl::base::PlannerStatus status;
  double seconds = 0.0;                                // wall time of solve()
  ompl::tools::Benchmark::RunProgressData progress;    // empty when the planner declares no property
  bool otherThreadSeen = false;                        // sampling stopped early (see above)
};

// Runs planner.solve() on the calling thread. The planner is set up. Exceptions pass through.
SampledSolve solveSampled(ompl::base::Planner& planner, double maxTime, unsigned long long maxMemoryBytes, double period);

}  // namespace panelsim::planning
