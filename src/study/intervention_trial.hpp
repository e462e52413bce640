#pragma once
// The trial of a study: one intervention, as `panelsim run` does it, without its record. The CLI's
// `study` and `edge` and the Python module's study() run this one.
#include "study/runner.hpp"

namespace panelsim::study {

TrialFunction interventionTrial();

}  // namespace panelsim::study
