#include "study/crossing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace panelsim::study {
namespace {

// Slopes in units of the window's half-width: a step rises over a millionth of it.
constexpr double kSlopeLimit = 1e6;
constexpr int kScanPoints = 241;
constexpr int kGolden = 80;

double softplus(double eta) { return eta > 0 ? eta + std::log1p(std::exp(-eta)) : std::log1p(std::exp(eta)); }

// The data in window units u = (x − centre) / half.
struct Scaled {
  std::vector<TrialGroup> groups;  // x in window units
  double centre, half, logit;
  double sign;  // of the slope: −1 falling, +1 rising

  Scaled(const std::vector<TrialGroup>& trials, double level, Direction direction, double windowLow, double windowHigh)
      : groups(trials), centre(0.5 * (windowLow + windowHigh)), half(0.5 * (windowHigh - windowLow)), logit(std::log(level / (1.0 - level))),
        sign(direction == Direction::Falling ? -1.0 : 1.0) {
    for (TrialGroup& g : groups) g.x = (g.x - centre) / half;
  }
  double logLikelihood(double u, double t) const {
    double l = 0.0;
    for (const TrialGroup& g : groups) {
      const double eta = logit + sign * t * (g.x - u);
      l -= g.successes * softplus(-eta) + (g.trials - g.successes) * softplus(eta);
    }
    return l;
  }
  // d l / d t and d² l / d t².
  std::pair<double, double> slopeDerivatives(double u, double t) const {
    double d = 0.0, dd = 0.0;
    for (const TrialGroup& g : groups) {
      const double eta = logit + sign * t * (g.x - u);
      const double p = 1.0 / (1.0 + std::exp(-eta));
      d += sign * (g.successes - g.trials * p) * (g.x - u);
      dd -= g.trials * p * (1.0 - p) * (g.x - u) * (g.x - u);
    }
    return {d, dd};
  }
  // The best curve through (u, level): maximises the log-likelihood, concave in the slope
  // magnitude t ≥ 0, by Newton's method kept inside a bracket. A derivative of exactly zero is
  // saturation (every trial's probability rounds to 0 or 1: a step), not a maximum, so the bracket
  // grows on through it up to the step's limit. Returns (log-likelihood, t).
  std::pair<double, double> profile(double u) const {
    if (slopeDerivatives(u, 0.0).first <= 0.0) return {logLikelihood(u, 0.0), 0.0};
    double below = 0.0, above = INFINITY, t = 1.0;
    for (int i = 0; i < 200; ++i) {
      const auto [d, dd] = slopeDerivatives(u, t);
      (d >= 0.0 ? below : above) = t;
      if (std::isinf(above)) {  // still rising: grow at least twofold, toward the step's limit
        if (t >= kSlopeLimit) break;
        t = std::min(kSlopeLimit, std::max(2.0 * t, dd < 0.0 ? t - d / dd : 0.0));
        continue;
      }
      const double newton = dd < 0.0 ? t - d / dd : NAN;
      const double next = newton > below && newton < above ? newton : 0.5 * (below + above);
      const bool done = std::abs(next - t) <= 1e-12 * t || above - below <= 1e-12 * above;
      t = next;
      if (done) break;
    }
    if (std::isinf(above)) return {logLikelihood(u, kSlopeLimit), kSlopeLimit};
    return {logLikelihood(u, t), t};
  }
};

// Candidates for x*: a fine scan of the window, every trial's value and the midpoints between
// neighbouring values (where a step's best place lies).
std::vector<double> candidates(const Scaled& s) {
  std::vector<double> u;
  for (int i = 0; i < kScanPoints; ++i) u.push_back(-1.0 + 2.0 * i / (kScanPoints - 1));
  std::vector<double> values;
  for (const TrialGroup& g : s.groups)
    if (g.x > -1.0 && g.x < 1.0) values.push_back(g.x);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  for (std::size_t i = 0; i < values.size(); ++i) {
    u.push_back(values[i]);
    if (i + 1 < values.size()) u.push_back(0.5 * (values[i] + values[i + 1]));
  }
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

// The best curve of all: its log-likelihood and its x* (in window units), the best candidate
// refined by golden section between its neighbours.
struct Top {
  double logLikelihood, at;
};
Top maximise(const Scaled& s, const std::vector<double>& u) {
  std::vector<double> l(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) l[i] = s.profile(u[i]).first;
  const auto best = static_cast<std::size_t>(std::max_element(l.begin(), l.end()) - l.begin());
  double top = l[best], centre = u[best];
  // A flat top (a step anywhere in a gap): the middle of the gap, which reaches to the candidates
  // either side (the trials bounding it). A rounded one: refined by golden section.
  std::size_t first = best, last = best;
  while (first > 0 && l[first - 1] >= top - 1e-9) --first;
  while (last + 1 < u.size() && l[last + 1] >= top - 1e-9) ++last;
  if (first != last) {
    centre = 0.5 * (u[first > 0 ? first - 1 : first] + u[last + 1 < u.size() ? last + 1 : last]);
    top = std::max(top, s.profile(centre).first);
  } else if (best > 0 && best + 1 < u.size()) {
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = u[best - 1], b = u[best + 1];
    for (int i = 0; i < kGolden && b - a > 1e-12; ++i) {
      const double c = b - ratio * (b - a), d = a + ratio * (b - a);
      if (s.profile(c).first > s.profile(d).first) b = d;
      else a = c;
    }
    const double refined = 0.5 * (a + b), lr = s.profile(refined).first;
    if (lr > top) {
      top = lr;
      centre = refined;
    }
  }
  return {top, centre};
}

// One bound of the interval where the profile deviance 2 (top − profile) stays within `cutoff`,
// side −1 the low one: walk out over the candidates to the first beyond it, then bisect.
void setBound(Crossing& out, const Scaled& s, const std::vector<double>& u, const Top& top, int side, double cutoff) {
  const auto deviance = [&](double at) { return 2.0 * (top.logLikelihood - s.profile(at).first); };
  double inside = top.at, outside = NAN;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const std::size_t i = side < 0 ? u.size() - 1 - k : k;
    if ((side < 0 && u[i] >= top.at) || (side > 0 && u[i] <= top.at)) continue;
    if (deviance(u[i]) > cutoff) {
      outside = u[i];
      break;
    }
    inside = u[i];
  }
  const bool open = std::isnan(outside);
  double bound = side < 0 ? -1.0 : 1.0;
  if (!open) {
    for (int i = 0; i < 60 && std::abs(outside - inside) > 1e-10; ++i) {
      const double mid = 0.5 * (inside + outside);
      (deviance(mid) > cutoff ? outside : inside) = mid;
    }
    bound = 0.5 * (inside + outside);
  }
  (side < 0 ? out.low : out.high) = s.centre + s.half * bound;
  (side < 0 ? out.lowOpen : out.highOpen) = open;
  (side < 0 ? out.cutoffLow : out.cutoffHigh) = cutoff;
}

}  // namespace

double Crossing::width() const { return lowOpen || highOpen ? std::numeric_limits<double>::infinity() : high - low; }

double crossingCurve(double level, double estimate, double slope, double x) {
  const double eta = std::log(level / (1.0 - level)) + slope * (x - estimate);
  return 1.0 / (1.0 + std::exp(-eta));
}

ProfilePoint profileAt(const std::vector<TrialGroup>& trials, double level, Direction direction, double x, double windowLow, double windowHigh) {
  const Scaled s(trials, level, direction, windowLow, windowHigh);
  const auto [l, t] = s.profile((x - s.centre) / s.half);
  return {l, s.sign * t / s.half, t >= kSlopeLimit};
}

Crossing fitCrossing(const std::vector<TrialGroup>& trials, double level, Direction direction, double windowLow, double windowHigh, double cutoffLow,
                     double cutoffHigh) {
  const Scaled s(trials, level, direction, windowLow, windowHigh);
  const std::vector<double> u = candidates(s);
  const Top top = maximise(s, u);
  Crossing out;
  out.logLikelihood = top.logLikelihood;
  const double t = s.profile(top.at).second;
  out.step = t >= kSlopeLimit;
  out.slope = s.sign * t / s.half;
  out.estimate = s.centre + s.half * top.at;
  for (const int side : {-1, 1}) setBound(out, s, u, top, side, side < 0 ? cutoffLow : cutoffHigh);
  return out;
}

double bestLogLikelihood(const std::vector<TrialGroup>& trials, double level, Direction direction, double windowLow, double windowHigh) {
  const Scaled s(trials, level, direction, windowLow, windowHigh);
  return maximise(s, candidates(s)).logLikelihood;
}

}  // namespace panelsim::study
