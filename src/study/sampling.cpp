#include "study/sampling.hpp"

#include <algorithm>

#include "core/random.hpp"

namespace panelsim::study {

std::uint64_t trialSeed(std::uint64_t studySeed, std::uint64_t index) {
  return core::streamSeed(studySeed, "trial " + std::to_string(index));
}

std::uint64_t gridSize(const StudySpec& spec) {
  std::uint64_t n = 1;
  for (const Factor& f : spec.factors)
    if (f.distribution == Distribution::Levels) n *= f.values.size();
  return n;
}

Sample sampleFactors(const StudySpec& spec, std::uint64_t index) {
  // Random factors draw from the trial's own "factors" stream; grid factors cycle, first fastest.
  core::RandomStream rng(trialSeed(spec.seed, index), "factors");
  Sample s;
  std::uint64_t cell = index % gridSize(spec);
  for (const Factor& f : spec.factors) {
    std::string value;
    switch (f.distribution) {
      case Distribution::Uniform: value = core::formatNumber(rng.uniform(f.a, f.b)); break;
      case Distribution::Normal: value = core::formatNumber(rng.normal(f.a, f.b)); break;
      case Distribution::TruncatedNormal: {
        // Rejection sampling, bounded: after 1000 misses (a window far in the tail) clamp.
        double x = rng.normal(f.a, f.b);
        for (int tries = 0; (x < f.min || x > f.max) && tries < 1000; ++tries) x = rng.normal(f.a, f.b);
        value = core::formatNumber(std::clamp(x, f.min, f.max));
        break;
      }
      case Distribution::Choice:
        value = f.values[std::min<std::size_t>(static_cast<std::size_t>(rng.uniform() * f.values.size()), f.values.size() - 1)];
        break;
      case Distribution::Levels:
        value = f.values[cell % f.values.size()];
        cell /= f.values.size();
        break;
      case Distribution::Fixed: value = f.values.front(); break;
    }
    s.overrides.emplace_back(f.keyPath, value);
    s.values.push_back(value);
  }
  return s;
}

}  // namespace panelsim::study
