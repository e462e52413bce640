#pragma once
// An edge run's results: OUT/edge.json, OUT/edge.md, and the plot of the fitted curve with its
// trials (scripts/plot_edge.py, matplotlib; without it a warning, the rest stays valid).
#include <filesystem>

#include "study/edge.hpp"

namespace panelsim::study {

// Where the crossing lies against the searched range, in words ("within the range", ...).
std::string whereOf(const EdgePlan& plan, const EdgeResult& result);

void writeEdge(const std::filesystem::path& dir, const EdgePlan& plan, const EdgeResult& result);
bool plotEdge(const std::filesystem::path& dir, const std::filesystem::path& dataDir);

}  // namespace panelsim::study
