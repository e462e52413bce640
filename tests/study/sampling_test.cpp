#include "study/sampling.hpp"

#include <gtest/gtest.h>

#include <set>

#include "study/study_support.hpp"

using namespace panelsim;

TEST(Sampling, DependsOnTheIndexAloneAndCyclesTheGrid) {
  const auto dir = test::freshDir("sampling");
  const auto file = test::writeStudy(dir,
                                     "factors:\n  vehicle.mass: {uniform: [90, 110]}\n"
                                     "  controller.visual_kinematic_controller: {levels: [true, false]}\n"
                                     "  vision.mode: {levels: [corners, ideal, image]}\n");
  const study::StudySpec s = study::loadStudy(file, test::sourceDir());
  EXPECT_EQ(study::gridSize(s), 6u);
  std::set<std::string> cells;
  for (std::uint64_t i = 0; i < 6; ++i) {
    const study::Sample a = study::sampleFactors(s, i), b = study::sampleFactors(s, i);
    EXPECT_EQ(a.values, b.values);
    const double mass = std::stod(a.values[0]);
    EXPECT_GE(mass, 90.0);
    EXPECT_LT(mass, 110.0);
    cells.insert(a.values[1] + "/" + a.values[2]);
  }
  EXPECT_EQ(cells.size(), 6u) << "six trials visit every cell of the grid once";
  EXPECT_NE(study::sampleFactors(s, 0).values[0], study::sampleFactors(s, 1).values[0]);
  EXPECT_NE(study::trialSeed(1, 0), study::trialSeed(1, 1));
  EXPECT_NE(study::trialSeed(1, 0), study::trialSeed(2, 0));
}
