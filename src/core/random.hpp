#pragma once
// Seeded random streams. Every noise source of a trial draws from its own stream, derived from
// the trial seed and the source's name, so adding a source or reordering draws in one never
// changes the numbers of another (../shared/DESIGN.md, "Determinism").
//
// The generator (xoshiro256**) and the distributions are written here rather than taken from
// <random>, whose distributions are implementation-defined: the same seed gives the same numbers
// with any standard library.
#include <cstdint>
#include <string_view>

namespace panelsim::core {

// Seed of the stream `name` of a trial seeded with `seed` (FNV-1a of the name mixed by splitmix64).
std::uint64_t streamSeed(std::uint64_t seed, std::string_view name);

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);
  // The stream `name` of the trial seeded with `seed`.
  RandomStream(std::uint64_t seed, std::string_view name) : RandomStream(streamSeed(seed, name)) {}

  std::uint64_t next();
  double uniform();                          // [0, 1)
  double uniform(double lo, double hi);      // [lo, hi)
  double normal();                           // standard normal (Marsaglia polar method)
  double normal(double mean, double stddev);

 private:
  std::uint64_t s_[4];
  bool hasSpare_ = false;
  double spare_ = 0.0;
};

}  // namespace panelsim::core
