// The procedure variants as world keys: project sets none, paper the seed paper's four, and an
// unknown name is an error naming the key.
#include "trial/flow.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

using namespace panelsim;

TEST(Flow, ProjectKeepsTheWorldsKeysAndPaperSetsThePapersProcedure) {
  EXPECT_TRUE(trial::flowOverrides("project").empty());
  const std::vector<model::Override> paper = trial::flowOverrides("paper");
  ASSERT_EQ(paper.size(), 4u);
  EXPECT_EQ(paper[0], model::Override("controller.approach", "direct"));
  EXPECT_EQ(paper[1], model::Override("controller.valve_stop", "position"));
  // They are keys a world accepts.
  const auto world = model::loadWorld(std::filesystem::path(PANELSIM_SOURCE_DIR) / "worlds" / "tank.yaml", PANELSIM_SOURCE_DIR, paper);
  EXPECT_EQ(world->robot->controller.approach, model::ApproachMode::Direct);
  EXPECT_EQ(world->robot->controller.valveStop, model::ValveStopMode::Position);
  EXPECT_FALSE(world->robot->controller.relocateSocket);
  EXPECT_TRUE(world->robot->controller.trackObject);
}

TEST(Flow, AnUnknownFlowIsAnErrorNamingTheKey) {
  try {
    trial::flowOverrides("papers");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "flow: 'papers' is not one of: project, paper");
  }
}
