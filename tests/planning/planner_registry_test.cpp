#include "planning/planner_registry.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "planning/ompl_planners.hpp"
#include "planning/ompl_session.hpp"
#include "planning/support.hpp"
#include "planning/test_planners.hpp"

using namespace panelsim;

namespace {

std::string loadError(const std::string& name, const std::string& yaml) {
  const auto file = test::scratchDir("registry") / (name + ".yaml");
  std::ofstream(file) << yaml;
  try {
    planning::loadPlannerSet(file);
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    const std::string prefix = file.string();
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
  }
  return "no error";
}

}  // namespace

TEST(PlannerRegistry, TheDefaultSetHasEveryRequiredPlanner) {
  const auto set = planning::loadPlannerSet(test::sourceDir() / "planners" / "default.yaml");
  std::vector<std::string> types;
  for (const auto& p : set) types.push_back(p.type);
  for (const char* required : {"RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "BITstar", "PRM", "PRMstar", "LazyPRM", "KPIECE1",
                               "BKPIECE1", "LBKPIECE1", "EST", "SBL", "FMT", "STRIDE"}) {
    EXPECT_NE(std::find(types.begin(), types.end(), required), types.end()) << required;
  }
}

TEST(PlannerRegistry, ParametersReachThePlannerByName) {
  const auto file = test::scratchDir("registry") / "params.yaml";
  std::ofstream(file) << "planners:\n  short: {planner: RRT, range: 0.25, goal_bias: 0.2, intermediate_states: true}\n";
  const auto set = planning::loadPlannerSet(file);
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].label, "short");
  EXPECT_EQ(set[0].type, "RRT");
  const planning::OmplSession session(1);
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(4);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  const auto planner = planning::makePlanner(set[0], si);
  EXPECT_EQ(planner->getName(), "short");
  std::string value;
  ASSERT_TRUE(planner->params().getParam("range", value));
  EXPECT_DOUBLE_EQ(std::stod(value), 0.25);
  ASSERT_TRUE(planner->params().getParam("goal_bias", value));
  EXPECT_DOUBLE_EQ(std::stod(value), 0.2);
  ASSERT_TRUE(planner->params().getParam("intermediate_states", value));
  EXPECT_EQ(value, "1");
}

TEST(PlannerRegistry, BadSetsAreLocatedErrors) {
  // OMPL's planners, then any a test of this binary registered.
  const std::string unknown = ":3: planners.Dijkstra: unknown planner 'Dijkstra' (known: RRTConnect, RRT, RRTstar, InformedRRTstar, BITstar, "
                              "ABITstar, AITstar, PRM, PRMstar, LazyPRM, LazyPRMstar, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, ProjEST, SBL, "
                              "FMT, BFMT, STRIDE, LazyRRT, TRRT, BiTRRT";
  EXPECT_EQ(loadError("unknown_planner", "planners:\n  RRTConnect: {}\n  Dijkstra: {}\n").substr(0, unknown.size()), unknown);
  EXPECT_EQ(loadError("unknown_type", "planners:\n  fast:\n    planner: RRTconnect\n").substr(0, 48), ":2: planners.fast.planner: unknown planner 'RRTc");
  EXPECT_EQ(loadError("unknown_param", "planners:\n  RRT:\n    rnage: 0.2\n"),
            ":3: planners.RRT.rnage: unknown parameter of RRT (it has: goal_bias, intermediate_states, range)");
  EXPECT_EQ(loadError("not_a_number", "planners:\n  RRT: {range: far}\n"), ":2: planners.RRT.range: expected a number, got 'far'");
  EXPECT_EQ(loadError("out_of_range", "planners:\n  RRT: {goal_bias: 1.5}\n"),
            ":2: planners.RRT.goal_bias: must be within [0, 1] (the range the planner declares), got 1.5");
  EXPECT_EQ(loadError("not_whole", "planners:\n  PRM: {max_nearest_neighbors: 12.5}\n"),
            ":2: planners.PRM.max_nearest_neighbors: takes whole numbers: 12.5 was stored as 12");
  EXPECT_EQ(loadError("list_value", "planners:\n  RRT:\n    range: [1, 2]\n"), ":3: planners.RRT.range: expected a single value");
  EXPECT_EQ(loadError("no_planners", "planner:\n  RRT: {}\n"), ":1: planners: missing (this key is required)");
  EXPECT_EQ(loadError("duplicate_label", "planners:\n  RRT: {}\n  PRM: {}\n  RRT: {range: 1}\n"), ":4: planners.RRT: duplicate key (first at line 2)");
  EXPECT_EQ(loadError("duplicate_param", "planners:\n  RRT:\n    range: 1\n    range: 2\n"), ":4: planners.RRT.range: duplicate key (first at line 3)");
  EXPECT_EQ(loadError("empty", "planners: {}\n"), ":1: planners: names no planner");
}

TEST(PlannerRegistry, PlannerOfTypeRejectsUnknownNames) {
  EXPECT_EQ(planning::plannerOfType("KPIECE1").type, "KPIECE1");
  EXPECT_THROW(planning::plannerOfType("KPIECE"), core::InputError);
}

TEST(PlannerRegistry, APlannerRegisteredByATestIsKnownLikeOmplsOwn) {
  test::registerTestPlanners();
  const auto& types = planning::plannerTypes();
  EXPECT_NE(std::find(types.begin(), types.end(), "SegfaultingRRTConnect"), types.end());
  const auto file = test::scratchDir("registry") / "registered.yaml";
  std::ofstream(file) << "planners:\n  crashing: {planner: SegfaultingRRTConnect, range: 0.5}\n";
  const auto set = planning::loadPlannerSet(file);
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].type, "SegfaultingRRTConnect");
  EXPECT_THROW(planning::registerPlannerType("RRT", nullptr), std::invalid_argument);
}
