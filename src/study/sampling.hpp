#pragma once
// Trial seeds and factor values: functions of (study seed, trial index) alone, so a trial gets the
// same world and the same noise whatever the thread count, shard or order it runs in.
#include <cstdint>
#include <string>
#include <vector>

#include "study/study_spec.hpp"

namespace panelsim::study {

std::uint64_t trialSeed(std::uint64_t studySeed, std::uint64_t index);

struct Sample {
  std::vector<model::Override> overrides;  // one per factor, in the study file's order
  std::vector<std::string> values;         // the same values, as written to trials.csv
};

Sample sampleFactors(const StudySpec& spec, std::uint64_t index);

// The number of combinations of the `levels` factors (1 when there are none).
std::uint64_t gridSize(const StudySpec& spec);

}  // namespace panelsim::study
