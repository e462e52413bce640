#pragma once
// Where `panelsim edge` puts its trials, batch by batch: a sequential design that decides each
// batch from the finished batches alone (so the run is the same for any thread count), and the
// grid it is measured against.
//
// Batch 0 is spread evenly over the range (stratified: one trial in each of `batch` equal slices,
// at a place within it drawn from the trial's own seed), and so is every batch until both outcomes
// have been seen. After that, each trial of a batch in turn goes to the point of the range (one of
// 201: its ends and places between, shifted by the trial's jitter) that most lowers the crossing's
// delta-method variance, Var x* = (M⁻¹)₀₀ / b² with M the expected Fisher information of the trials
// so far in (1, x − x*), averaged over the curves the trials still allow: 9 values of x* evenly
// over its 95% interval, each with the slope b of its best curve, weighed by exp(−D / 2), D the
// profile deviance of fitCrossing. That is c-optimality for the crossing averaged over its
// confidence distribution (pseudo-Bayesian c-optimality, Chaloner & Larntz 1989); at one curve
// alone (the locally optimal design, Wu 1985) a wrong early slope keeps the batches where they
// cannot correct it, and on simulated slow curves it did worse.
// While the trials do not overlap (every success on one side of every failure) the best curve is
// a step, whose information is nil off the gap: half of each batch then fills the gap, drawn
// (stratified) from the crossing's confidence density over its 95% interval within the range, as a
// bisection would, and the other half goes by the variance of the curves of finite slope beside it.
// (Filling the gap with the whole batch, as the design before did, narrows a steep smooth curve's
// interval too soon: simulated at 24–36 trials its 95% interval held such a crossing 76–87% of the
// time; with half the batch 83–92%.) Still short of 95%, and not the profile interval's fault
// alone: on a 6-level grid the same fit's χ² interval holds the same curves 93–100% of the time
// at 36 trials, so the shortfall is the design's, which puts its trials where the interval so far
// says the crossing is (bench/edge_interval_coverage, --design grid). Hence the reported interval
// is calibrated by runs of the design itself (reportedCrossing).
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
  int gridLevels = 6;            // trial i at level (i / period) mod gridLevels (the comparison)
  // The study's grid of `levels` factors, which cycles with the trial index (sampling.hpp): the
  // grid keeps each of its values for that many trials in a row, so that every value meets every
  // cell of the study's grid alike (with trial i at level i mod gridLevels, a 3-level gust factor
  // would meet value 0 only ever at its first level).
  int period = 1;
  int calibrationRuns = 100;  // simulated runs of the design per bound and round (reportedCrossing)
  // The window the crossing is searched in: the range and half a range either side.
  double windowLow() const { return low - 0.5 * (high - low); }
  double windowHigh() const { return high + 0.5 * (high - low); }
};

// Which way success goes with the factor: the sign of the slope of a Firth-penalised logistic fit
// (finite even when the trials do not overlap); falling when nothing tells.
Direction directionOf(const std::vector<TrialGroup>& trials);

// The crossing as the design sees it: fitCrossing over its window in the fitted direction.
Crossing estimateCrossing(const EdgeDesign& design, const std::vector<TrialGroup>& trials);

// The crossing `edge` reports: estimateCrossing's with its deviance cutoff calibrated by the
// parametric bootstrap of the whole design, the likelihood-ratio test of x* = each bound inverted
// with its null distribution simulated (crossing.hpp): design.calibrationRuns runs of this design
// with as many trials, simulated (from `seed`) at the best curve through the bound, each refitted;
// the cutoff is the 0.95 quantile of their profile deviance at the bound, the larger of the two
// bounds' and at least χ²₁(0.95), and both bounds move out to it; then once more at the bounds it
// gives. The design places its batches by the uncalibrated fit, a small fraction of this one's cost.
Crossing reportedCrossing(const EdgeDesign& design, const std::vector<TrialGroup>& trials, std::uint64_t seed);

// The delta-method variance of the crossing x* estimated from trials at x (one entry a trial) when
// the truth is the curve through (x*, level) with slope b: (M⁻¹)₀₀ / b², M the expected Fisher
// information in (1, x − x*). +∞ when M is singular (a slope the trials cannot tell).
double crossingVariance(const std::vector<double>& x, double level, double estimate, double slope);

// The factor values of the trials first, first + 1, ..., first + jitter.size() − 1, given the
// trials of the batches before (in any order). jitter[k] ∈ [0, 1) is drawn from trial first + k's
// own seed.
std::vector<double> placeBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, std::uint64_t first,
                               const std::vector<double>& jitter);

// The design run on a simulated truth (success probability as a function of the factor) for
// `trials` trials, drawing outcomes and jitter from `seed`: the trials it ran (those at the same
// value in one group), and the crossing they give. What the comparison with the grid, the
// coverage program (bench/edge_interval_coverage.cpp) and the tests use.
std::vector<TrialGroup> simulateTrials(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed);
Crossing simulateEdge(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed);

// How the run compares with a grid of design.gridLevels values over the same range: both designs
// simulated at the fitted curve (the curve the run's trials give) with the same fit and interval,
// median widths over many runs, so that one design's luck in the one run made does not decide it:
struct GridComparison {
  int levels = 6;
  int runs = 0;                      // simulated runs per design and size
  double designWidthAtSameTrials = 0.0;  // this design's median width with as many trials
  double widthAtSameTrials = 0.0;    // the grid's, with as many trials
  int trialsForSameWidth = -1;       // the fewest grid trials (a multiple of levels) whose median width
                                     // is at most this design's median; −1 when not within maxTrials
  int maxTrials = 0;
};
GridComparison compareWithGrid(const EdgeDesign& design, const Crossing& fitted, int trials, std::uint64_t seed);

}  // namespace panelsim::study
