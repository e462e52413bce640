// The planner-set reader: YAML text as planners/<set>.yaml, each planner made through OMPL and
// its parameters set by name (seeds: planners/*.yaml).
#include <ompl/util/Console.h>

#include "fuzz_support.hpp"
#include "planning/planner_registry.hpp"

using namespace panelsim;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // OMPL's warnings about odd parameters are noise here
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeInput(data, size, "planners/fuzz.yaml");
  fuzz::expectLocatedErrors([&] { planning::loadPlannerSet(file); });
  return 0;
}
