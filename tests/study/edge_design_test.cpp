#include "study/edge_design.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"

using namespace panelsim;

namespace {

double smooth(double x) { return 1.0 / (1.0 + std::exp(-(2.7 - 6.0 * x))); }
const double kSmoothCrossing = (2.7 - std::log(9.0)) / 6.0;
double sharp(double x) { return x < 0.62 ? 1.0 : 0.0; }

}  // namespace

TEST(EdgeDesign, TheFirstBatchIsSpreadOverTheRangeAndLaterOnesFollowTheInterval) {
  study::EdgeDesign d{0.0, 1.0, 0.9, 6};
  const std::vector<double> jitter{0.5, 0.1, 0.9, 0.5, 0.5, 0.0};
  const std::vector<double> first = study::placeBatch(d, {}, 0, jitter);
  ASSERT_EQ(first.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(first[k], (k + jitter[k]) / 6.0, 1e-12);
  // After a sharp limit at 0.62 is seen, the next batch lies around it.
  std::vector<study::TrialGroup> seen;
  for (const double x : first) seen.push_back({x, 1, x < 0.62 ? 1 : 0});
  const study::Crossing c = study::estimateCrossing(d, seen);
  const std::vector<double> next = study::placeBatch(d, seen, 6, jitter);
  for (const double x : next) {
    EXPECT_GE(x, std::max(0.0, c.low));
    EXPECT_LE(x, std::min(1.0, c.high));
  }
  EXPECT_EQ(next, study::placeBatch(d, seen, 6, jitter)) << "a function of what it is given alone";
}

// On a slow, noisy decline (success 97% at the range's low end, 8% at its high end, crossing 90%
// at 0.2: the shape of the shipped currents edges) the design's trials lower the crossing's
// variance below a 6-level grid's with as many: judged at the true curve, over seeded runs.
TEST(EdgeDesign, ItsTrialsLowerTheCrossingsVarianceBelowAGrids) {
  const double estimate = 0.2, slope = -5.87;
  const auto truth = [&](double x) { return study::crossingCurve(0.9, estimate, slope, x); };
  std::vector<double> grid;
  for (int i = 0; i < 36; ++i) grid.push_back((i % 6) / 5.0);
  const double gridVariance = study::crossingVariance(grid, 0.9, estimate, slope);
  const study::EdgeDesign d{0.0, 1.0, 0.9, 6};
  int lower = 0;
  const int runs = 20;
  for (int seed = 1; seed <= runs; ++seed) {
    // The design's places, replayed as simulateEdge draws them.
    core::RandomStream rng(static_cast<std::uint64_t>(seed), "edge simulation");
    std::vector<study::TrialGroup> done;
    std::vector<double> placed;
    for (int first = 0; first < 36; first += 6) {
      std::vector<double> jitter(6);
      for (double& j : jitter) j = rng.uniform();
      for (const double x : study::placeBatch(d, done, static_cast<std::uint64_t>(first), jitter)) {
        done.push_back({x, 1, rng.uniform() < truth(x) ? 1 : 0});
        placed.push_back(x);
      }
    }
    lower += study::crossingVariance(placed, 0.9, estimate, slope) < gridVariance;
  }
  EXPECT_GE(lower, 16) << "of " << runs;
  EXPECT_EQ(study::crossingVariance(std::vector<double>(36, estimate), 0.9, estimate, slope), INFINITY) << "one value tells no slope";
  // And the widths that decide: the design's median with 36 trials against the grid's.
  const study::GridComparison g = study::compareWithGrid(d, study::Crossing{estimate, 0, 0, false, false, slope}, 36, 5);
  EXPECT_LT(g.designWidthAtSameTrials, 0.85 * g.widthAtSameTrials);
  EXPECT_GT(g.trialsForSameWidth, 36);
}

TEST(EdgeDesign, TheGridCyclesItsLevels) {
  study::EdgeDesign d{0.0, 1.0, 0.9, 6, true, 6};
  const std::vector<double> x = study::placeBatch(d, {}, 4, std::vector<double>(4, 0.3));
  EXPECT_EQ(x, (std::vector<double>{0.8, 1.0, 0.0, 0.2}));
  // Beside a study's 3-level factor each value is kept for 3 trials, to meet all 3 levels.
  d.period = 3;
  EXPECT_EQ(study::placeBatch(d, {}, 15, std::vector<double>(6, 0.3)), (std::vector<double>{1.0, 1.0, 1.0, 0.0, 0.0, 0.0}));
}

// Coverage of the design's own 95% interval (χ²₁, uncalibrated: the one it places batches by) over
// seeded simulated runs of 36 trials: a smooth curve and a sharp limit. A sharp limit is covered
// every time (the interval holds the gap). The reported, calibrated interval holds this one.
TEST(EdgeDesign, IntervalsCoverTheTruth) {
  const study::EdgeDesign d{0.0, 1.0, 0.9, 6};
  int smoothCovered = 0, sharpCovered = 0;
  const int runs = 60;
  for (int seed = 1; seed <= runs; ++seed) {
    const study::Crossing a = study::simulateEdge(d, 36, smooth, static_cast<std::uint64_t>(seed));
    smoothCovered += a.low <= kSmoothCrossing && kSmoothCrossing <= a.high;
    const study::Crossing b = study::simulateEdge(d, 36, sharp, static_cast<std::uint64_t>(seed));
    sharpCovered += b.low <= 0.62 && 0.62 <= b.high;
  }
  EXPECT_EQ(sharpCovered, runs);
  // 95% nominal: 60 runs cover at least 52 times with probability 0.99 at a true 95%.
  EXPECT_GE(smoothCovered, 52);
}

// The reported interval: each bound's cutoff from simulated runs of the design at the curve
// through it, never below χ²₁(0.95), so it holds the uncalibrated interval; the same for the
// same seed. On a steep smooth curve the design's runs put the deviance at a bound well past 3.84.
TEST(EdgeDesign, TheReportedIntervalIsCalibratedByRunsOfTheDesign) {
  study::EdgeDesign d{0.0, 1.0, 0.9, 6};
  d.calibrationRuns = 40;  // fewer than edge's, to keep the test cheap: the properties hold for any
  const auto steep = [](double x) { return study::crossingCurve(0.9, 0.5, -60.0, x); };
  const std::vector<study::TrialGroup> trials = study::simulateTrials(d, 36, steep, 11);
  const study::Crossing c = study::estimateCrossing(d, trials);
  ASSERT_FALSE(c.lowOpen || c.highOpen);
  const study::Crossing r = study::reportedCrossing(d, trials, 5);
  EXPECT_EQ(r.estimate, c.estimate);
  EXPECT_GT(r.cutoffLow, 5.0);
  EXPECT_EQ(r.cutoffHigh, r.cutoffLow) << "one cutoff, the larger bound's";
  EXPECT_LE(r.low, c.low);
  EXPECT_GE(r.high, c.high);
  const study::Crossing again = study::reportedCrossing(d, trials, 5);
  EXPECT_EQ(again.low, r.low);
  EXPECT_EQ(again.high, r.high);
  EXPECT_NE(study::reportedCrossing(d, trials, 6).cutoffLow, r.cutoffLow) << "drawn from the seed";
}

// A sharp limit stays a step, its reported interval holding the gap between the last success and
// the first failure.
TEST(EdgeDesign, TheReportedIntervalOfAStepHoldsTheGap) {
  study::EdgeDesign d{0.0, 1.0, 0.9, 6};
  d.calibrationRuns = 40;
  const std::vector<study::TrialGroup> trials = study::simulateTrials(d, 36, sharp, 3);
  double lastSuccess = -INFINITY, firstFailure = INFINITY;
  for (const study::TrialGroup& g : trials) {
    if (g.successes > 0) lastSuccess = std::max(lastSuccess, g.x);
    if (g.successes < g.trials) firstFailure = std::min(firstFailure, g.x);
  }
  ASSERT_LT(lastSuccess, firstFailure);
  const study::Crossing r = study::reportedCrossing(d, trials, 5);
  EXPECT_TRUE(r.step);
  EXPECT_LE(r.low, lastSuccess);
  EXPECT_GE(r.high, firstFailure - 1e-5);
  EXPECT_LT(r.width(), 0.1);
}
