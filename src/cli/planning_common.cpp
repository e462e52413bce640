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

}  // namespace panelsim::cli
