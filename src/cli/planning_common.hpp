#pragma once
// What the planning subcommands (plan, check, bench-planners) share: picking a planner by name,
// and what ends a single plan.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <string>

#include "model/world_spec.hpp"
#include "planning/planner.hpp"
#include "planning/planner_registry.hpp"

namespace panelsim::cli {

// The planner set a command reads by default: planners/default.yaml under the data folder.
std::filesystem::path defaultPlannerSet();

// A planner by name: a label of the planner set `set` (with its parameters), else an OMPL planner
// type with its defaults. An unknown name is an InputError.
planning::PlannerSpec findPlanner(const std::string& name, const std::filesystem::path& set);

// What ends a plan of `plan` and `check`: as in a trial, a budget of collision checks (so the same
// seed gives the same path on a loaded CI runner too) and a wall-clock guard; 0 takes the world's
// controller.planning_checks and planning_time.
struct PlanLimits {
  std::uint64_t checks = 0;
  double time = 0.0;
};
void addPlanLimitOptions(CLI::App* command, PlanLimits& limits);
void applyPlanLimits(const PlanLimits& limits, const model::ControllerSpec& controller, planning::PlanOptions& options);

}  // namespace panelsim::cli
