#pragma once
// Planner sets (planners/*.yaml): which OMPL planners to run and with which parameters.
//
//   planners:
//     RRTConnect: {range: 0.5}          # the key is the label; the planner type defaults to it
//     RRT_short: {planner: RRT, range: 0.1, goal_bias: 0.1}
//
// Parameters reach OMPL by name through the planner's own ParamSet (the names and ranges each
// planner declares, as OMPL's own benchmarking tools set them), so no planner or parameter is
// special-cased here. Every problem is found when the file is loaded: an unknown planner, an
// unknown parameter, a value the parameter does not take or outside the range the planner declares
// for it is a located error (file:line: key: reason).
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace panelsim::planning {

struct PlannerParam {
  std::string name;
  std::string value;  // as written
  core::SourceLocation where;
};

struct PlannerSpec {
  std::string label;  // names the planner in logs and tables
  std::string type;   // the OMPL planner (one of plannerTypes())
  std::vector<PlannerParam> params;
  core::SourceLocation where;
  std::string keyPath;  // "planners.RRT_short"
};

// The OMPL geometric planners the registry knows, by the names used in planner sets.
const std::vector<std::string>& plannerTypes();

// Reads and validates a planner set. Throws core::InputError, located.
std::vector<PlannerSpec> loadPlannerSet(const std::filesystem::path& file);

// A planner of the given type with OMPL's default parameters; an unknown type is an InputError.
PlannerSpec plannerOfType(const std::string& type);

}  // namespace panelsim::planning
