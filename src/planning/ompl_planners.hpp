#pragma once
// Builds an OMPL planner from a PlannerSpec (internal to the planning layer). Call inside an
// OmplSession: planners create their random generators when constructed.
#include <ompl/base/Planner.h>

#include "planning/planner_registry.hpp"

namespace panelsim::planning {

// The planner, named by the spec's label, with every parameter set through its ParamSet.
// Throws core::InputError located at the spec for an unknown type, parameter or value.
ompl::base::PlannerPtr makePlanner(const PlannerSpec& spec, const ompl::base::SpaceInformationPtr& si);

}  // namespace panelsim::planning
