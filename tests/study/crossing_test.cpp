#include "study/crossing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

using namespace panelsim;

TEST(Crossing, FindsTheLevelOfAKnownCurve) {
  // Success 1 / (1 + exp(−(2.7 − 6 x))) crosses 0.9 at x = (2.7 − ln 9) / 6 = 0.0838.
  const double truth = (2.7 - std::log(9.0)) / 6.0;
  core::RandomStream rng(3, "crossing test");
  std::vector<study::TrialGroup> trials;
  for (int level = 0; level <= 10; ++level) {
    study::TrialGroup g{0.1 * level, 200, 0};
    for (int k = 0; k < g.trials; ++k) g.successes += rng.uniform() < 1.0 / (1.0 + std::exp(-(2.7 - 6.0 * g.x))) ? 1 : 0;
    trials.push_back(g);
  }
  const study::Crossing c = study::fitCrossing(trials, 0.9, study::Direction::Falling, -0.5, 1.5);
  EXPECT_FALSE(c.step);
  EXPECT_FALSE(c.lowOpen || c.highOpen);
  EXPECT_LT(c.low, truth);
  EXPECT_GT(c.high, truth);
  EXPECT_NEAR(c.estimate, truth, 0.03);
  EXPECT_NEAR(c.slope, -6.0, 0.6);
  EXPECT_LT(c.width(), 0.08);
  EXPECT_NEAR(study::crossingCurve(0.9, c.estimate, c.slope, c.estimate), 0.9, 1e-12);
  // The profile is highest at the estimate, and 3.84 lower at the bounds.
  const double top = study::profileAt(trials, 0.9, study::Direction::Falling, c.estimate, -0.5, 1.5).logLikelihood;
  EXPECT_NEAR(top, c.logLikelihood, 1e-9);
  EXPECT_NEAR(2 * (top - study::profileAt(trials, 0.9, study::Direction::Falling, c.high, -0.5, 1.5).logLikelihood), 3.841458820694124, 1e-6);
}

TEST(Crossing, TrialsThatDoNotOverlapGiveAStepInTheGap) {
  // Every trial below 0.62 succeeds, every one above fails: a sharp limit.
  std::vector<study::TrialGroup> trials;
  for (int i = 0; i < 40; ++i) {
    const double x = 0.025 * i + 0.01;
    trials.push_back({x, 1, x < 0.62 ? 1 : 0});
  }
  const study::Crossing c = study::fitCrossing(trials, 0.9, study::Direction::Falling, -0.5, 1.5);
  EXPECT_TRUE(c.step);
  EXPECT_NEAR(c.estimate, 0.5 * (0.61 + 0.635), 1e-9);  // the middle of the gap
  EXPECT_LE(c.low, 0.61);   // the interval holds the gap...
  EXPECT_GE(c.high, 0.635 - 1e-5);  // up to the first failure: a crossing past it would give that failure 90%
  EXPECT_GT(c.low, 0.3);    // ...and not much more than the evidence for 90% reaches
  EXPECT_LT(c.high, 0.7);
}

TEST(Crossing, AllSuccessesLeaveTheFarSideOpen) {
  std::vector<study::TrialGroup> trials{{0.0, 5, 5}, {0.5, 5, 5}, {1.0, 5, 5}};
  const study::Crossing c = study::fitCrossing(trials, 0.9, study::Direction::Falling, -0.5, 1.5);
  EXPECT_TRUE(c.highOpen);
  EXPECT_FALSE(std::isfinite(c.width()));
}

TEST(Crossing, ALargerCutoffWidensTheIntervalAroundTheSameEstimate) {
  std::vector<study::TrialGroup> trials{{0.0, 4, 4}, {0.2, 4, 4}, {0.4, 4, 3}, {0.6, 4, 2}, {0.8, 4, 1}, {1.0, 4, 0}};
  const study::Crossing c = study::fitCrossing(trials, 0.9, study::Direction::Falling, -0.5, 1.5);
  const study::Crossing wide = study::fitCrossing(trials, 0.9, study::Direction::Falling, -0.5, 1.5, 6.0, 8.0);
  EXPECT_EQ(c.cutoffLow, study::kChiSquare95);
  EXPECT_EQ(wide.estimate, c.estimate);
  EXPECT_EQ(wide.logLikelihood, c.logLikelihood);
  EXPECT_LT(wide.low, c.low);
  EXPECT_GT(wide.high, c.high);
  EXPECT_EQ(wide.cutoffLow, 6.0);
  EXPECT_EQ(wide.cutoffHigh, 8.0);
  // Each bound where the profile deviance reaches its own cutoff.
  const auto deviance = [&](double x) {
    return 2 * (c.logLikelihood - study::profileAt(trials, 0.9, study::Direction::Falling, x, -0.5, 1.5).logLikelihood);
  };
  EXPECT_NEAR(deviance(wide.low), 6.0, 1e-6);
  EXPECT_NEAR(deviance(wide.high), 8.0, 1e-6);
  EXPECT_NEAR(study::bestLogLikelihood(trials, 0.9, study::Direction::Falling, -0.5, 1.5), c.logLikelihood, 1e-12);
}
