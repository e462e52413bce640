#include "study/intervention_trial.hpp"

#include <gtest/gtest.h>

#include "trial/intervention.hpp"
#include "study/study_support.hpp"

using namespace panelsim;

// The study's trial is the intervention itself, not a stand-in: the same outcome and numbers as
// runIntervention for the same world, tasks, seed and limit.
TEST(InterventionTrial, IsTheInterventionOfTheSameSeed) {
  const auto world = model::loadWorld(test::sourceDir() / "worlds" / "tank.yaml", test::sourceDir());
  trial::InterventionOptions options;
  options.timeLimit = 60.0;
  const trial::TrialResult direct = trial::runIntervention(world, {model::Task::Valve}, 4, options).result;
  const trial::TrialResult viaStudy = study::interventionTrial()(world, {model::Task::Valve}, 4, 60.0);
  EXPECT_TRUE(viaStudy.success());
  EXPECT_EQ(viaStudy.seed, 4u);
  EXPECT_EQ(viaStudy.simulatedTime, direct.simulatedTime);
  ASSERT_EQ(viaStudy.phases.size(), direct.phases.size());
  for (std::size_t i = 0; i < direct.phases.size(); ++i) EXPECT_EQ(viaStudy.phases[i].end, direct.phases[i].end);
  ASSERT_EQ(viaStudy.waypointErrors.size(), direct.waypointErrors.size());
  for (std::size_t i = 0; i < direct.waypointErrors.size(); ++i) EXPECT_EQ(viaStudy.waypointErrors[i].targetError, direct.waypointErrors[i].targetError);
}
