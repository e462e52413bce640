#include "study/edge_design.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/random.hpp"
#include "study/logistic.hpp"
#include "study/statistics.hpp"

namespace panelsim::study {
namespace {

constexpr int kDensityPoints = 201;
constexpr int kPriorPoints = 9;   // curves the variance is averaged over
constexpr int kCandidates = 201;  // places in the range a trial may go
constexpr int kComparisonRuns = 200;  // simulated runs per design and size in the comparison
constexpr int kCalibrationRounds = 2;  // at the χ² bounds, then at the bounds that gives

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

Crossing reportedCrossing(const EdgeDesign& design, const std::vector<TrialGroup>& trials, std::uint64_t seed) {
  const Direction direction = directionOf(trials);
  Crossing c = fitCrossing(trials, design.level, direction, design.windowLow(), design.windowHigh());
  int n = 0;
  for (const TrialGroup& g : trials) n += g.trials;
  // The 0.95 quantile of the profile deviance at x* = at over runs of the design at the null's
  // best curve (its slope at the constrained estimate).
  const auto quantileAt = [&](double at, const std::string& name) {
    const double slope = profileAt(trials, design.level, direction, at, design.windowLow(), design.windowHigh()).slope;
    const auto truth = [&](double x) { return crossingCurve(design.level, at, slope, x); };
    std::vector<double> deviance;
    for (int run = 0; run < design.calibrationRuns; ++run) {
      const std::vector<TrialGroup> drawn = simulateTrials(design, n, truth, core::streamSeed(seed, name + " " + std::to_string(run)));
      const Direction d = directionOf(drawn);
      deviance.push_back(2.0 * (bestLogLikelihood(drawn, design.level, d, design.windowLow(), design.windowHigh()) -
                                profileAt(drawn, design.level, d, at, design.windowLow(), design.windowHigh()).logLikelihood));
    }
    return quantile(deviance, 0.95);
  };
  double cutoff = kChiSquare95;
  for (int round = 0; round < kCalibrationRounds; ++round) {
    const double before = cutoff;
    if (!c.lowOpen) cutoff = std::max(cutoff, quantileAt(c.low, "edge calibration low " + std::to_string(round)));
    if (!c.highOpen) cutoff = std::max(cutoff, quantileAt(c.high, "edge calibration high " + std::to_string(round)));
    if (cutoff == before) break;
    c = fitCrossing(trials, design.level, direction, design.windowLow(), design.windowHigh(), cutoff, cutoff);
  }
  return c;
}

namespace {

// The expected information of the trials at one curve, in (1, x − x*), trial by trial.
struct Information {
  double level, estimate, slope;
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d of(double x) const {
    const double p = crossingCurve(level, estimate, slope, x);
    const Eigen::Vector2d z(1.0, x - estimate);
    return p * (1.0 - p) * z * z.transpose();
  }
  // (M⁻¹)₀₀ / b² with M = m + more.
  double variance(const Eigen::Matrix2d& more = Eigen::Matrix2d::Zero()) const {
    const Eigen::Matrix2d all = m + more;
    const double det = all.determinant();
    return det > 1e-12 * std::max(1.0, all.squaredNorm()) ? all(1, 1) / det / (slope * slope) : INFINITY;
  }
};

// The confidence distribution of the crossing over [a, b], discretised; its cumulative sum by
// the trapezoid rule.
std::vector<double> densityBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, Direction direction, const Crossing& c,
                                 const std::vector<double>& jitter) {
  const double range = design.high - design.low;
  double a = c.lowOpen ? design.low : std::max(design.low, c.low);
  double b = c.highOpen ? design.high : std::min(design.high, c.high);
  if (b - a < 1e-3 * range) {
    // The interval is narrower than a thousandth of the range, or lies outside it: a small
    // window at its nearest point within the range.
    const double centre = std::clamp(c.estimate, design.low, design.high);
    a = std::max(design.low, centre - 5e-4 * range);
    b = std::min(design.high, centre + 5e-4 * range);
  }
  std::vector<double> x(kDensityPoints), cdf(kDensityPoints, 0.0);
  double previous = 0.0;
  for (int m = 0; m < kDensityPoints; ++m) {
    x[m] = a + (b - a) * m / (kDensityPoints - 1);
    const double deviance = 2.0 * (c.logLikelihood - profileAt(before, design.level, direction, x[m], design.windowLow(), design.windowHigh()).logLikelihood);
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

// Greedy, trial by trial: the candidate that most lowers the crossing's variance averaged over the
// curves of finite slope the trials still allow (edge_design.hpp). Empty when there is none.
std::vector<double> varianceBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, Direction direction, const Crossing& c,
                                  const std::vector<double>& jitter) {
  const double a = c.lowOpen ? design.windowLow() : c.low, b = c.highOpen ? design.windowHigh() : c.high;
  std::vector<Information> curves;
  std::vector<double> weights;
  for (int m = 0; m < kPriorPoints; ++m) {
    const double x = a + (b - a) * (m + 0.5) / kPriorPoints;
    const ProfilePoint p = profileAt(before, design.level, direction, x, design.windowLow(), design.windowHigh());
    if (p.step || p.slope == 0.0) continue;  // a step's information is nil off its gap; a flat curve has no crossing
    Information info{design.level, x, p.slope};
    for (const TrialGroup& g : before) info.m += g.trials * info.of(g.x);
    if (!std::isfinite(info.variance())) continue;
    curves.push_back(info);
    weights.push_back(std::exp(-std::max(0.0, c.logLikelihood - p.logLikelihood)));
  }
  if (curves.empty()) return {};
  std::vector<double> out;
  for (const double j : jitter) {
    // The range's ends, and kCandidates − 2 places between, shifted by the trial's jitter so that
    // trials do not pile on round values (where a sharp limit may lie exactly).
    double best = INFINITY, at = design.low;
    for (int i = 0; i < kCandidates; ++i) {
      const double t = i == 0 || i == kCandidates - 1 ? i : i - 1 + j;
      const double x = design.low + (design.high - design.low) * t / (kCandidates - 1);
      double v = 0.0;
      for (std::size_t m = 0; m < curves.size(); ++m) v += weights[m] * curves[m].variance(curves[m].of(x));
      if (v < best) {
        best = v;
        at = x;
      }
    }
    out.push_back(at);
    for (Information& info : curves) info.m += info.of(at);
  }
  return out;
}

}  // namespace

double crossingVariance(const std::vector<double>& x, double level, double estimate, double slope) {
  Information info{level, estimate, slope};
  for (const double v : x) info.m += info.of(v);
  return info.variance();
}

std::vector<double> placeBatch(const EdgeDesign& design, const std::vector<TrialGroup>& before, std::uint64_t first,
                               const std::vector<double>& jitter) {
  const double range = design.high - design.low;
  if (design.grid) {
    std::vector<double> x;
    for (std::size_t k = 0; k < jitter.size(); ++k) {
      const auto level = static_cast<double>((first + k) / static_cast<std::uint64_t>(design.period) % static_cast<std::uint64_t>(design.gridLevels));
      x.push_back(design.low + range * level / (design.gridLevels - 1));
    }
    return x;
  }
  // Until both outcomes are seen, nothing says where the crossing is: spread over the range.
  if (!outcomesVary(before)) return stratified(design.low, design.high, jitter);
  const Direction direction = directionOf(before);
  const Crossing c = fitCrossing(before, design.level, direction, design.windowLow(), design.windowHigh());
  // While the fit is a step, every other trial fills the gap; the rest go where the curves of
  // finite slope beside it would be told apart.
  const auto half = jitter.begin() + static_cast<std::ptrdiff_t>(c.step ? jitter.size() / 2 : jitter.size());
  std::vector<double> x = varianceBatch(design, before, direction, c, std::vector<double>(jitter.begin(), half));
  if (x.size() == jitter.size()) return x;
  const std::vector<double> gapJitter(jitter.begin() + static_cast<std::ptrdiff_t>(x.size()), jitter.end());
  const std::vector<double> gap = densityBatch(design, before, direction, c, gapJitter);
  x.insert(x.end(), gap.begin(), gap.end());
  return x;
}

std::vector<TrialGroup> simulateTrials(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed) {
  core::RandomStream rng(seed, "edge simulation");
  std::vector<TrialGroup> done;  // trials at the same value in one group: the same likelihood, a cheaper fit
  for (int first = 0; first < trials; first += design.batch) {
    std::vector<double> jitter(static_cast<std::size_t>(std::min(design.batch, trials - first)));
    for (double& j : jitter) j = rng.uniform();
    for (const double x : placeBatch(design, done, static_cast<std::uint64_t>(first), jitter)) {
      const int success = rng.uniform() < truth(x) ? 1 : 0;
      const auto same = std::find_if(done.begin(), done.end(), [&](const TrialGroup& g) { return g.x == x; });
      if (same == done.end()) done.push_back({x, 1, success});
      else {
        ++same->trials;
        same->successes += success;
      }
    }
  }
  return done;
}

Crossing simulateEdge(const EdgeDesign& design, int trials, const std::function<double(double)>& truth, std::uint64_t seed) {
  return estimateCrossing(design, simulateTrials(design, trials, truth, seed));
}

GridComparison compareWithGrid(const EdgeDesign& design, const Crossing& fitted, int trials, std::uint64_t seed) {
  GridComparison out;
  out.levels = design.gridLevels;
  out.runs = kComparisonRuns;
  out.maxTrials = 50 * std::max(trials, design.gridLevels);
  const auto truth = [&](double x) { return crossingCurve(design.level, fitted.estimate, fitted.slope, x); };
  EdgeDesign grid = design;
  grid.grid = true;
  // A step's outcomes at the grid's values are certain: one run tells its width.
  bool certain = true;
  for (int level = 0; level < design.gridLevels; ++level) {
    const double p = truth(design.low + (design.high - design.low) * level / (design.gridLevels - 1));
    certain = certain && (p < 1e-12 || p > 1.0 - 1e-12);
  }
  const auto medianWidth = [&](const EdgeDesign& d, int n) {
    std::vector<double> widths;
    const int runs = d.grid && certain ? 1 : kComparisonRuns;
    for (int run = 0; run < runs; ++run) {
      const std::string name = std::string(d.grid ? "grid" : "design") + " comparison " + std::to_string(n) + " " + std::to_string(run);
      widths.push_back(simulateEdge(d, n, truth, core::streamSeed(seed, name)).width());
    }
    return median(widths);
  };
  out.designWidthAtSameTrials = medianWidth(design, trials);
  out.widthAtSameTrials = medianWidth(grid, trials);
  const double width = out.designWidthAtSameTrials;
  if (!std::isfinite(width)) return out;
  // The fewest trials, a multiple of the levels: double until the width is reached, then bisect.
  int below = 0, above = 1;  // in multiples of the levels
  while (medianWidth(grid, above * design.gridLevels) > width) {
    below = above;
    above *= 2;
    if (above * design.gridLevels > out.maxTrials) return out;
  }
  while (above - below > 1) {
    const int mid = (below + above) / 2;
    (medianWidth(grid, mid * design.gridLevels) > width ? below : above) = mid;
  }
  out.trialsForSameWidth = above * design.gridLevels;
  return out;
}

}  // namespace panelsim::study
