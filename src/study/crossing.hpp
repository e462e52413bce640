#pragma once
// Where a task's success, falling (or rising) with one factor, crosses a level: the value x* at
// which a logistic curve P(x) = 1 / (1 + exp(−(L + b (x − x*)))), L = logit(level), passes the
// level, with its 95% profile likelihood interval: the x* whose best curve (over the slope b, of
// the given sign) is within χ²₁(0.95) / 2 of the best of all in log-likelihood.
//
// Unpenalised on purpose, unlike the ranking: trials that do not overlap (every success below
// every failure, as a sharp physical limit gives) make the best curve a step anywhere in the gap
// between the last success and the first failure, and the profile likelihood then says just that
// (the interval holds the gap, plus how far the evidence for "success ≥ level" reaches). Firth's
// penalty would keep the slope finite and pull the crossing of a high level into the successes.
//
// The interval `edge` reports is this one with a calibrated cutoff instead of χ²₁(0.95) = 3.84
// (edge_design.hpp, reportedCrossing). Its sequential design puts its trials where the interval so
// far says the crossing is, and then the deviance at the true crossing is no χ²₁: simulated
// (build/bench/edge_interval_coverage: logistic curves from gentle to steep, crossing mid-range
// and near an end, 200 runs a row), the χ² interval held the true crossing 85.5% of the time at
// 24–36 trials (80.5–96.5% by curve) and 92.3% at 72, where the same fit on a 6-level grid holds
// the same curves 93–100% at 36. So each bound is tested as the parametric bootstrap of the
// likelihood-ratio test does, its nuisance (the slope) at the estimate constrained to the null
// (DiCiccio, Martin & Stern 2001; Lee & Young 2005), and with the data drawn as this design draws
// them: runs of the design at the best curve through the bound, the 0.95 quantile of their
// deviance at it the cutoff. Measured after, on the same curves at 24 and 36 trials (20 runs a row,
// the bootstrap costing seconds a fit): 95.0% (304 of 320 runs, Wilson [92.0, 96.9]; the χ²
// interval 85.3% on the same runs), each curve 85–100%, steps 80 of 80; the price is width, the
// median 1.3–2.2 times the χ² one. The cutoff is never below 3.84, so the reported interval holds
// this one, and a step's still holds the gap.
#include <vector>

#include "study/logistic.hpp"

namespace panelsim::study {

// Trials at one value of the factor.
struct TrialGroup {
  double x = 0.0;
  int trials = 0;
  int successes = 0;
};

enum class Direction { Falling, Rising };  // success as the factor grows

struct Crossing {
  double estimate = 0.0;       // x*; the middle of the gap when the best curve is a step
  double low = 0.0, high = 0.0;  // 95% profile likelihood interval
  bool lowOpen = false, highOpen = false;  // no bound within the window searched
  double slope = 0.0;          // b of the best curve, per unit of x (signed; ±slopeLimit for a step)
  bool step = false;           // the trials do not overlap: the best curve is a step
  double logLikelihood = 0.0;  // of the best curve
  double cutoffLow = kChiSquare95, cutoffHigh = kChiSquare95;  // the profile deviance at each bound
  double width() const;        // high − low; +∞ when open
};

// The window is where x* is looked for (and an interval reaching past it is open); a step's slope
// is capped so that the curve rises over a millionth of the window. Each bound lies where the
// profile deviance reaches its cutoff: χ²₁(0.95) unless calibrated (edge_design.hpp).
Crossing fitCrossing(const std::vector<TrialGroup>& trials, double level, Direction direction, double windowLow, double windowHigh,
                     double cutoffLow = kChiSquare95, double cutoffHigh = kChiSquare95);

// The best curve's log-likelihood alone (fitCrossing's, without its interval).
double bestLogLikelihood(const std::vector<TrialGroup>& trials, double level, Direction direction, double windowLow, double windowHigh);

// The best curve through (x, level): its log-likelihood (2 (Crossing::logLikelihood − this) is the
// profile deviance at x, by which the sequential design weighs the places the crossing may be)
// and its slope per unit of x (signed; ±the step's limit when the trials leave it unbounded).
struct ProfilePoint {
  double logLikelihood = 0.0;
  double slope = 0.0;
  bool step = false;
};
ProfilePoint profileAt(const std::vector<TrialGroup>& trials, double level, Direction direction, double x, double windowLow, double windowHigh);

// Success probability of the curve through (x*, level) with slope b at x.
double crossingCurve(double level, double estimate, double slope, double x);

}  // namespace panelsim::study
