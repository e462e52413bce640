#pragma once
// Where `panelsim edge` puts its trials, batch by batch: a sequential design that decides each
// batch from the finished batches alone (so the run is the same for any thread count), and the
// grid it is measured against.
//
// Batch 0 is spread evenly over the range (stratified: one trial in each of `batch` equal slices,
// at a place within it drawn from the trial's own seed). Every later batch is drawn, stratified in
// the same way, from the crossing's current confidence distribution: density ∝ exp(−D(x) / 2),
// D the profile deviance of fitCrossing, over its 95% interval within the range. Trials go where
// the crossing may still be, most where it most likely is; outside the interval the outcome is
// already known and a trial would narrow nothing. As the interval narrows, so does the batch,
// tending to the design that is optimal for one quantile of a logistic curve (every trial at the
// crossing itself; Wu 1985), without ever leaving the slope unmeasured.
#include <cstdint>
#include <functional>
#include <vector>

#include "study/crossing.hpp"

namespace panelsim::study {

struct EdgeDesign {
  double low = 0.0, high = 1.0;  // the factor's range: every trial lies within it
  double level = 0.9;            // the success level whose crossing is sought
  int batch = 6;
  bool grid = false;             // instead: a fixed grid of gridLevels values over the range,
  int gridLevels = 6;            // trial i at level i mod gridLevels (the comparison)
  // The window the crossing is searched in: the range and half a range either side.
  double windowLow() const { return low - 0.5 * (high - low); }
  double windowHigh() const { return high + 0.5 * (high - low); }
};

// Which way success goes with the factor: the sign of the slope of a Firth-penalised logistic fit
// (finite even when the trials do not overlap); falling when nothing tells.
Direction directionOf(const std::vector<TrialGroup>& trials);

// The crossing as the design sees it: fitCrossing over its window in the fitted direction.
Crossing estimateCrossing(const EdgeDesign& design, const std::vector<TrialGroup>& trials);

// The factor values of the trials first, first + 1, ..., first + jitter.size() − 1, given the
// trials of the batches before (in any order). jitter[k] ∈ [0, 1) is drawn from trial first + k's
// own seed.
std::vector<double> placeBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, std::uint64_t first,
                               const std::vector<double>& jitter);

// The design run on a simulated truth (success probability as a function of the factor) for
// `trials` trials, drawing outcomes and jitter from `seed`: what the comparison with the grid and
// the tests use.
Crossing simulateEdge(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed);

// How the run compares with a grid of design.gridLevels values over the same range, judged at the
// fitted curve by simulation (200 runs per size, the median width; the same fit and interval):
struct GridComparison {
  int levels = 6;
  double widthAtSameTrials = 0.0;  // the grid's median interval width with as many trials
  int trialsForSameWidth = -1;     // the fewest (a multiple of levels) whose median width is at most
                                   // the run's; −1 when not within maxTrials
  int maxTrials = 0;
};
GridComparison compareWithGrid(const EdgeDesign& design, const Crossing& fitted, int trials, double width, std::uint64_t seed);

}  // namespace panelsim::study
