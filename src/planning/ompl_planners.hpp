#pragma once
// Builds an OMPL planner from a PlannerSpec (internal to the planning layer). Call inside an
// OmplSession: planners create their random generators when constructed.
#include <ompl/base/Planner.h>

#include <functional>
#include <string>

#include "planning/planner_registry.hpp"

namespace panelsim::planning {

// The planner, named by the spec's label, with every parameter set through its ParamSet.
// Throws core::InputError located at the spec for an unknown type, parameter or value.
ompl::base::PlannerPtr makePlanner(const PlannerSpec& spec, const ompl::base::SpaceInformationPtr& si);

// Adds a planner type to the registry, after OMPL's: it is then known to plannerTypes(),
// planner sets and makePlanner like any other. The hook for tests (a planner that crashes on
// purpose); panelsim registers none. Call before anything reads the registry from another
// thread. Throws std::invalid_argument for a name the registry has already.
using PlannerAllocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;
void registerPlannerType(const std::string& name, PlannerAllocator allocate);

}  // namespace panelsim::planning
