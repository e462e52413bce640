#pragma once
// What the planning subcommands (plan, check, bench-planners) share: picking a planner by name.
#include <filesystem>
#include <string>

#include "planning/planner_registry.hpp"

namespace panelsim::cli {

// The planner set a command reads by default: planners/default.yaml under the data folder.
std::filesystem::path defaultPlannerSet();

// A planner by name: a label of the planner set `set` (with its parameters), else an OMPL planner
// type with its defaults. An unknown name is an InputError.
planning::PlannerSpec findPlanner(const std::string& name, const std::filesystem::path& set);

}  // namespace panelsim::cli
