#pragma once
// OMPL draws all its random numbers from one process-wide seed generator: every ompl::RNG object
// (inside planners, samplers and the path simplifier) takes its seed from it when it is
// constructed, and ompl::RNG::setSeed re-seeds the generator for the whole process. So a planning
// call is reproducible only if the generator is seeded right before its OMPL objects are built,
// and nobody else builds OMPL objects until it is done.
//
// An OmplSession is that guarantee: it holds a process-wide mutex for its lifetime and seeds the
// generator when it starts. Every use of OMPL in panelsim (planning, validating planner sets,
// benchmarks) happens inside one, from building the SimpleSetup to the simplified path. Trials
// planning at once in one process therefore take turns: planning is milliseconds against seconds
// of simulation per trial, and it is the price of a seed that does not leak from one trial into
// another. Calls from one thread must not nest (the mutex is not recursive).
//
// What stays non-deterministic even so: planners that stop on time rather than on a first
// solution (RRT*, Informed RRT*, BIT*, PRM*, FMT's batches) run as many iterations as the clock
// allows, and PRM grows its roadmap in a thread of its own (../shared/FACTS.md).
#include <cstdint>
#include <mutex>

namespace panelsim::planning {

class OmplSession {
 public:
  // Locks, quiets OMPL's console output (warnings and errors still reach stderr), seeds.
  explicit OmplSession(std::uint64_t seed);
  OmplSession(const OmplSession&) = delete;
  OmplSession& operator=(const OmplSession&) = delete;

  // OMPL's seed for a panelsim seed: 32 bits, never 0 (OMPL refuses 0).
  static std::uint32_t omplSeed(std::uint64_t seed);

 private:
  std::unique_lock<std::mutex> lock_;
};

}  // namespace panelsim::planning
