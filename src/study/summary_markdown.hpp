#pragma once
// summary.md: a StudySummary as the tables a reader of a study wants first (success with
// Wilson intervals, errors in mm, forces in N, the factor ranking, the failures with the command
// that replays the first of each).
#include <string>

#include "study/summary.hpp"

namespace panelsim::study {

std::string summaryMarkdown(const StudySummary& summary);

}  // namespace panelsim::study
