#pragma once
// Finished benchmark runs on their way from a child process to the benchmark through a pipe: one
// message per run, sent the moment the run ends, so that a crash later loses nothing before it.
// A message is its body's length in decimal and a newline, then the body: the run's index, its
// crash reason, its properties and progress samples, every string written as `<length>:<bytes>`
// (no escaping: any byte may appear). Internal to the planning layer.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planning/planner_run.hpp"

namespace panelsim::planning {

std::string encodeRun(int run, const PlannerRun& record);

// Takes every complete message off the front of `buffer`, leaving a partial last one there.
// Throws std::runtime_error for bytes that are no message.
std::vector<std::pair<int, PlannerRun>> takeRuns(std::string& buffer);

}  // namespace panelsim::planning
