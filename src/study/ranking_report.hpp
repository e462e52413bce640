#pragma once
// The factor ranking as summary.json and summary.md write it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/ranking.hpp"

namespace panelsim::study {

// {"method": ..., "success": [per task], "target_error_mm": [per task]}; an open bound is null.
nlohmann::json rankingJson(const std::vector<Ranking>& rankings);

// A Markdown section: per task and response, the factors strongest first with their intervals.
std::string rankingMarkdown(const std::vector<Ranking>& rankings);

}  // namespace panelsim::study
