#include "study/ranking.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "study/factor_value.hpp"
#include "study/linear_fit.hpp"
#include "study/logistic.hpp"

namespace panelsim::study {
namespace {

constexpr double kZ95 = 1.959963984540054;
// How far either side of an estimate a profile interval is searched, in log-odds: e^30 is an
// odds ratio no study could tell from infinity.
constexpr double kProfileReach = 30.0;

// The design matrix: an intercept, then each factor's columns, with where each column came from.
struct Design {
  Eigen::MatrixXd X;
  std::vector<FactorEffect> factors;               // effects still empty but for their levels
  std::vector<std::pair<std::size_t, std::size_t>> column;  // (factor, effect) of X's column 1, 2, ...
};

Design designOf(const std::vector<FactorColumn>& columns, const std::vector<std::size_t>& rows) {
  const auto n = static_cast<Eigen::Index>(rows.size());
  std::vector<Eigen::VectorXd> built{Eigen::VectorXd::Ones(n)};
  Design d;
  Eigen::Index rank = 1;
  // A column that adds nothing to the columns before it (a factor varied in step with another)
  // is aliased: left out of the fit and reported as not estimable.
  const auto add = [&](Eigen::VectorXd column, std::size_t factor, std::size_t effect) {
    Eigen::MatrixXd trial(n, static_cast<Eigen::Index>(built.size()) + 1);
    for (std::size_t c = 0; c < built.size(); ++c) trial.col(static_cast<Eigen::Index>(c)) = built[c];
    trial.col(trial.cols() - 1) = column;
    const Eigen::Index r = trial.colPivHouseholderQr().rank();
    if (r == rank) {
      d.factors[factor].effects[effect].aliased = true;
      return;
    }
    rank = r;
    built.push_back(std::move(column));
    d.column.emplace_back(factor, effect);
  };
  for (const FactorColumn& c : columns) {
    FactorEffect f;
    f.factor = c.key;
    f.numeric = c.numeric;
    if (c.numeric) {
      Eigen::VectorXd x(n);
      for (Eigen::Index i = 0; i < n; ++i) x[i] = numberOf(c.values[rows[static_cast<std::size_t>(i)]]).value_or(NAN);
      const double mean = x.mean();
      const double sd = n > 1 ? std::sqrt((x.array() - mean).square().sum() / static_cast<double>(n - 1)) : 0.0;
      if (!(sd > 0.0)) continue;  // not varied among these trials
      f.twoSd = 2.0 * sd;
      f.effects.push_back({});
      d.factors.push_back(f);
      add((x.array() - mean) / f.twoSd, d.factors.size() - 1, 0);
      continue;
    }
    std::vector<std::string> levels;
    for (const std::size_t r : rows)
      if (std::find(levels.begin(), levels.end(), c.values[r]) == levels.end()) levels.push_back(c.values[r]);
    if (levels.size() < 2) continue;
    f.reference = levels.front();
    if (std::all_of(levels.begin(), levels.end(), [](const std::string& v) { return numberOf(v).has_value(); }))
      std::stable_sort(levels.begin() + 1, levels.end(), [](const std::string& a, const std::string& b) { return *numberOf(a) < *numberOf(b); });
    for (std::size_t k = 1; k < levels.size(); ++k) f.effects.push_back({levels[k]});
    d.factors.push_back(f);
    for (std::size_t k = 1; k < levels.size(); ++k) {
      Eigen::VectorXd dummy(n);
      for (Eigen::Index i = 0; i < n; ++i) dummy[i] = c.values[rows[static_cast<std::size_t>(i)]] == levels[k] ? 1.0 : 0.0;
      add(std::move(dummy), d.factors.size() - 1, k - 1);
    }
  }
  d.X.resize(n, static_cast<Eigen::Index>(built.size()));
  for (std::size_t c = 0; c < built.size(); ++c) d.X.col(static_cast<Eigen::Index>(c)) = built[c];
  return d;
}

}  // namespace

Ranking rankFactors(const std::string& task, Response response, const std::vector<FactorColumn>& factors,
                    const std::vector<std::optional<double>>& observed) {
  Ranking out;
  out.task = task;
  out.response = response;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < observed.size(); ++i)
    if (observed[i]) rows.push_back(i);
  out.trials = static_cast<int>(rows.size());
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) y[static_cast<Eigen::Index>(i)] = *observed[rows[i]] * (response == Response::TargetError ? 1000.0 : 1.0);
  if (response == Response::Success) out.successes = static_cast<int>(y.sum());

  Design d = designOf(factors, rows);
  if (d.factors.empty()) {
    out.note = "no factor varies among these trials";
    return out;
  }
  if (y.size() < d.X.cols() + 2) {
    out.note = "too few trials (" + std::to_string(y.size()) + ") for " + std::to_string(d.X.cols()) + " coefficients";
    return out;
  }
  if (response == Response::Success && (out.successes == 0 || out.successes == out.trials)) {
    out.note = out.successes == 0 ? "no trial succeeded: nothing to tell the factors apart by" : "every trial succeeded: nothing to tell the factors apart by";
    return out;
  }

  if (response == Response::Success) {
    const LogisticFit fit = fitLogistic(d.X, y, Penalty::Firth);
    if (!fit.converged) {
      out.note = "the penalised likelihood did not converge";
      return out;
    }
    const std::vector<bool> separated = separatedColumns(d.X, y);
    for (std::size_t c = 0; c < d.column.size(); ++c) {
      const auto j = static_cast<int>(c + 1);
      const ProfileInterval ci = profileInterval(d.X, y, fit, j, Penalty::Firth, kProfileReach);
      Effect& e = d.factors[d.column[c].first].effects[d.column[c].second];
      e.estimate = fit.beta[j];
      e.low = ci.lowOpen ? -INFINITY : ci.low;
      e.high = ci.highOpen ? INFINITY : ci.high;
      e.separated = separated[static_cast<std::size_t>(j)];
    }
  } else {
    const LinearFit fit = fitLeastSquares(d.X, y);
    for (std::size_t c = 0; c < d.column.size(); ++c) {
      const auto j = static_cast<Eigen::Index>(c + 1);
      Effect& e = d.factors[d.column[c].first].effects[d.column[c].second];
      e.estimate = fit.beta[j];
      e.low = fit.beta[j] - kZ95 * fit.standardError[j];
      e.high = fit.beta[j] + kZ95 * fit.standardError[j];
    }
  }
  for (FactorEffect& f : d.factors)
    for (const Effect& e : f.effects)
      if (!e.aliased) f.strength = std::max(f.strength, std::abs(e.estimate));
  out.factors = std::move(d.factors);
  std::stable_sort(out.factors.begin(), out.factors.end(), [](const FactorEffect& a, const FactorEffect& b) { return a.strength > b.strength; });
  return out;
}

}  // namespace panelsim::study
