#include "cli/planning_common.hpp"

#include "cli/common.hpp"

namespace panelsim::cli {

std::filesystem::path defaultPlannerSet() { return dataDir() / "planners" / "default.yaml"; }

planning::PlannerSpec findPlanner(const std::string& name, const std::filesystem::path& set) {
  std::error_code ec;
  if (std::filesystem::exists(set, ec) || ec)  // ec: a name the system refuses, which the reader reports
    for (const auto& spec : planning::loadPlannerSet(set))
      if (spec.label == name) return spec;
  return planning::plannerOfType(name);
}

void addPlanLimitOptions(CLI::App* command, PlanLimits& limits) {
  command->add_option("--checks", limits.checks,
                      "Collision checks that end the planning (default: the world's controller.planning_checks, 500000):\n"
                      "a planner that stops at its first solution stops sooner, an anytime one (RRTstar, ...) refines until then")
      ->check(wholeNumber(1));
  command->add_option("--time", limits.time, "Wall-clock guard, s (default: the world's controller.planning_time, 60); a plan it ends is not reproducible")
      ->check(CLI::PositiveNumber);
}

void applyPlanLimits(const PlanLimits& limits, const model::ControllerSpec& controller, planning::PlanOptions& options) {
  options.checkBudget = limits.checks > 0 ? limits.checks : static_cast<std::uint64_t>(controller.planningChecks);
  options.timeLimit = limits.time > 0.0 ? limits.time : controller.planningTime;
}

}  // namespace panelsim::cli
