#include "planning/problem_family.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planning/support.hpp"

using namespace panelsim;

namespace {

planning::FamilySpec shipped(const std::string& name) {
  return planning::loadFamily(test::sourceDir() / "planners" / "families" / (name + ".yaml"), test::sourceDir(), test::loadRobot);
}

planning::FamilySample sample(const planning::FamilySpec& f, int n, std::uint64_t seed) {
  return planning::sampleFamily(f, n, seed, [](const std::string&) {});
}

}  // namespace

TEST(ProblemFamily, TheSameSeedGivesTheSameProblems) {
  const auto family = shipped("clutter");
  const auto a = sample(family, 3, 7), b = sample(family, 3, 7), c = sample(family, 3, 8);
  ASSERT_EQ(a.problems.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.problems[i].bench.slug, "clutter_00" + std::to_string(i));
    EXPECT_EQ(a.problems[i].parameters, b.problems[i].parameters);
    EXPECT_EQ(a.problems[i].bench.problem.start, b.problems[i].bench.problem.start);
    EXPECT_DOUBLE_EQ(a.problems[i].difficulty.straightClearance, b.problems[i].difficulty.straightClearance);
  }
  EXPECT_NE(a.problems[0].parameters, c.problems[0].parameters);
}

TEST(ProblemFamily, SampledValuesStayInTheirRangesAndReachTheCollisionWorld) {
  const auto family = shipped("cage");
  const auto s = sample(family, 4, 3);
  for (const auto& p : s.problems) {
    ASSERT_TRUE(p.difficulty.opening);
    EXPECT_GE(*p.difficulty.opening, 0.10);
    EXPECT_LE(*p.difficulty.opening, 0.13);
    EXPECT_EQ(p.blocks, 8);
    for (const auto& [name, value] : p.parameters) {
      if (name == "panel.yaw") {
        EXPECT_LE(std::abs(value), 0.05);
      }
    }
    EXPECT_GE(p.bench.problem.scene->model().environmentIndex("cage_top"), 0);
  }
}

TEST(ProblemFamily, TheStraightPathMeasuresHowMuchTheClutterBlocks) {
  // Without clutter the valve's approach is a straight line (issue 16); the cage's plate is across it.
  const auto free = planning::straightPathDifficulty(test::valveApproach(test::tankModel()));
  EXPECT_EQ(free.straightBlocked, 0.0);
  EXPECT_GT(free.straightClearance, 0.0);
  EXPECT_GT(free.straightLength, 0.0);
  const auto s = sample(shipped("cage"), 4, 3);
  int blocked = 0;
  for (const auto& p : s.problems) blocked += p.difficulty.straightBlocked > 0.0 ? 1 : 0;
  EXPECT_GT(blocked, 0);
}

TEST(ProblemFamily, AFamilyWhoseProblemsCannotBePosedIsAnError) {
  // A box over both devices: every draw's goals collide.
  const auto file = test::scratchDir("problem_family") / "buried.yaml";
  std::ofstream(file) << "name: buried\nproblems: [valve_pre_manipulation]\nclutter:\n  - {kind: box, x: 0, y: -0.17, width: 0.6, height: 0.3, depth: 0.5}\n";
  const auto family = planning::loadFamily(file, test::sourceDir(), test::loadRobot);
  try {
    sample(family, 1, 1);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("only 0 of 1 problems could be posed in 50 draws"), std::string::npos) << e.what();
  }
}
