#include "study/edge_design.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/random.hpp"
#include "study/logistic.hpp"

namespace panelsim::study {
namespace {

constexpr int kDensityPoints = 201;
constexpr int kGridRuns = 200;  // simulated grid runs per size in the comparison

bool outcomesVary(const std::vector<TrialGroup>& trials) {
  int n = 0, k = 0;
  for (const TrialGroup& g : trials) {
    n += g.trials;
    k += g.successes;
  }
  return k > 0 && k < n;
}

// Stratified over [a, b]: slice k of jitter.size(), at jitter[k] within it.
std::vector<double> stratified(double a, double b, const std::vector<double>& jitter) {
  std::vector<double> x;
  for (std::size_t k = 0; k < jitter.size(); ++k) x.push_back(a + (b - a) * (static_cast<double>(k) + jitter[k]) / static_cast<double>(jitter.size()));
  return x;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

Direction directionOf(const std::vector<TrialGroup>& trials) {
  int rows = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const TrialGroup& g : trials) {
    rows += g.trials;
    lo = std::min(lo, g.x);
    hi = std::max(hi, g.x);
  }
  if (rows == 0 || !(hi > lo)) return Direction::Falling;
  Eigen::MatrixXd X(rows, 2);
  Eigen::VectorXd y(rows);
  int r = 0;
  for (const TrialGroup& g : trials)
    for (int k = 0; k < g.trials; ++k, ++r) {
      X.row(r) << 1.0, (g.x - lo) / (hi - lo);
      y[r] = k < g.successes ? 1.0 : 0.0;
    }
  return fitLogistic(X, y, Penalty::Firth).beta[1] > 0.0 ? Direction::Rising : Direction::Falling;
}

Crossing estimateCrossing(const EdgeDesign& design, const std::vector<TrialGroup>& trials) {
  return fitCrossing(trials, design.level, directionOf(trials), design.windowLow(), design.windowHigh());
}

std::vector<double> placeBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, std::uint64_t first,
                               const std::vector<double>& jitter) {
  const double range = design.high - design.low;
  if (design.grid) {
    std::vector<double> x;
    for (std::size_t k = 0; k < jitter.size(); ++k) {
      const auto level = static_cast<double>((first + k) % static_cast<std::uint64_t>(design.gridLevels));
      x.push_back(design.low + range * level / (design.gridLevels - 1));
    }
    return x;
  }
  // Until both outcomes are seen, nothing says where the crossing is: spread over the range.
  if (!outcomesVary(before)) return stratified(design.low, design.high, jitter);
  const Direction direction = directionOf(before);
  const Crossing c = fitCrossing(before, design.level, direction, design.windowLow(), design.windowHigh());
  double a = c.lowOpen ? design.low : std::max(design.low, c.low);
  double b = c.highOpen ? design.high : std::min(design.high, c.high);
  if (b - a < 1e-3 * range) {
    // The interval is narrower than a thousandth of the range, or lies outside it: a small
    // window at its nearest point within the range.
    const double centre = std::clamp(c.estimate, design.low, design.high);
    a = std::max(design.low, centre - 5e-4 * range);
    b = std::min(design.high, centre + 5e-4 * range);
  }
  // The confidence density exp(−D / 2) over [a, b], its cumulative sum by the trapezoid rule.
  std::vector<double> x(kDensityPoints), cdf(kDensityPoints, 0.0);
  double previous = 0.0;
  for (int m = 0; m < kDensityPoints; ++m) {
    x[m] = a + (b - a) * m / (kDensityPoints - 1);
    const double deviance = 2.0 * (c.logLikelihood - profileLogLikelihood(before, design.level, direction, x[m], design.windowLow(), design.windowHigh()));
    const double density = std::exp(-0.5 * std::max(deviance, 0.0));
    if (m > 0) cdf[m] = cdf[m - 1] + 0.5 * (density + previous);
    previous = density;
  }
  if (!(cdf.back() > 0.0)) return stratified(a, b, jitter);
  std::vector<double> out;
  for (std::size_t k = 0; k < jitter.size(); ++k) {
    const double target = cdf.back() * (static_cast<double>(k) + jitter[k]) / static_cast<double>(jitter.size());
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const auto m = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - cdf.begin(), 1, kDensityPoints - 1));
    const double span = cdf[m] - cdf[m - 1];
    out.push_back(x[m - 1] + (x[m] - x[m - 1]) * (span > 0.0 ? (target - cdf[m - 1]) / span : 0.5));
  }
  return out;
}

Crossing simulateEdge(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed) {
  core::RandomStream rng(seed, "edge simulation");
  std::vector<TrialGroup> done;
  for (int first = 0; first < trials; first += design.batch) {
    std::vector<double> jitter(static_cast<std::size_t>(std::min(design.batch, trials - first)));
    for (double& j : jitter) j = rng.uniform();
    for (const double x : placeBatch(design, done, static_cast<std::uint64_t>(first), jitter)) done.push_back({x, 1, rng.uniform() < truth(x) ? 1 : 0});
  }
  return estimateCrossing(design, done);
}

GridComparison compareWithGrid(const EdgeDesign& design, const Crossing& fitted, int trials, double width, std::uint64_t seed) {
  GridComparison out;
  out.levels = design.gridLevels;
  out.maxTrials = 50 * std::max(trials, design.gridLevels);
  const Direction direction = fitted.slope > 0.0 ? Direction::Rising : Direction::Falling;
  const double range = design.high - design.low;
  // The grid's median width with n trials, at the fitted curve.
  // A step's outcomes are certain: one run tells the width.
  bool certain = true;
  for (int level = 0; level < design.gridLevels; ++level) {
    const double p = crossingCurve(design.level, fitted.estimate, fitted.slope, design.low + range * level / (design.gridLevels - 1));
    certain = certain && (p < 1e-12 || p > 1.0 - 1e-12);
  }
  const auto gridWidth = [&](int n) {
    core::RandomStream rng(seed, "grid comparison " + std::to_string(n));
    std::vector<double> widths;
    for (int run = 0; run < (certain ? 1 : kGridRuns); ++run) {
      std::vector<TrialGroup> groups;
      for (int level = 0; level < design.gridLevels; ++level) {
        TrialGroup g{design.low + range * level / (design.gridLevels - 1), n / design.gridLevels + (level < n % design.gridLevels ? 1 : 0), 0};
        const double p = crossingCurve(design.level, fitted.estimate, fitted.slope, g.x);
        for (int k = 0; k < g.trials; ++k) g.successes += rng.uniform() < p ? 1 : 0;
        groups.push_back(g);
      }
      widths.push_back(fitCrossing(groups, design.level, direction, design.windowLow(), design.windowHigh()).width());
    }
    return median(widths);
  };
  out.widthAtSameTrials = gridWidth(trials);
  if (!std::isfinite(width)) return out;
  // The fewest trials, a multiple of the levels: double until the width is reached, then bisect.
  int below = 0, above = 1;  // in multiples of the levels
  while (gridWidth(above * design.gridLevels) > width) {
    below = above;
    above *= 2;
    if (above * design.gridLevels > out.maxTrials) return out;
  }
  while (above - below > 1) {
    const int mid = (below + above) / 2;
    (gridWidth(mid * design.gridLevels) > width ? below : above) = mid;
  }
  out.trialsForSameWidth = above * design.gridLevels;
  return out;
}

}  // namespace panelsim::study
