#pragma once
// summary.json: a StudySummary as JSON (rates as {n, successes, rate, wilson95}, errors in m,
// forces in N), which scripts/plot_study.py and outside tools read.
#include <nlohmann/json.hpp>

#include "study/summary.hpp"

namespace panelsim::study {

nlohmann::json summaryJson(const StudySummary& summary);

}  // namespace panelsim::study
