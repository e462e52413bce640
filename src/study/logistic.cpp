#include "study/logistic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace panelsim::study {
namespace {

constexpr double kMaxStep = 5.0;    // logistf's maxstep: a Newton step moves no coefficient further
constexpr int kMaxIterations = 200;
constexpr double kStepTolerance = 1e-10;

// log(1 + e^η) without overflow.
double softplus(double eta) { return eta > 0 ? eta + std::log1p(std::exp(-eta)) : std::log1p(std::exp(eta)); }
double logistic(double eta) { return eta >= 0 ? 1.0 / (1.0 + std::exp(-eta)) : std::exp(eta) / (1.0 + std::exp(eta)); }

Eigen::VectorXd probabilities(const Eigen::MatrixXd& X, const Eigen::VectorXd& beta) {
  Eigen::VectorXd p = X * beta;
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = logistic(p[i]);
  return p;
}

// log det of a symmetric matrix that should be positive definite; −∞ when it is not.
double logDeterminant(const Eigen::MatrixXd& m) {
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const double d = llt.matrixL()(i, i);
    if (!(d > 0.0)) return -std::numeric_limits<double>::infinity();
    sum += 2.0 * std::log(d);
  }
  return sum;
}

}  // namespace

Eigen::MatrixXd information(const Eigen::MatrixXd& X, const Eigen::VectorXd& beta) {
  const Eigen::VectorXd p = probabilities(X, beta);
  const Eigen::VectorXd w = p.array() * (1.0 - p.array());
  return X.transpose() * w.asDiagonal() * X;
}

double logLikelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& beta, Penalty penalty) {
  const Eigen::VectorXd eta = X * beta;
  double l = 0.0;
  for (Eigen::Index i = 0; i < eta.size(); ++i) l += y[i] * eta[i] - softplus(eta[i]);
  if (penalty == Penalty::Firth) l += 0.5 * logDeterminant(information(X, beta));
  return l;
}

namespace {

struct Step {
  Eigen::VectorXd beta;  // after the step
  double logLikelihood;
  double size;           // the full Newton step's largest component, before capping and halving
  bool ascended;         // false when no step length raised the likelihood
};

// One Newton–Raphson step on the free coefficients (the modified score under Firth), capped at
// kMaxStep and halved until the (penalised) likelihood does not fall.
Step newtonStep(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& beta, double l, Penalty penalty,
                const std::vector<Eigen::Index>& free) {
  const Eigen::VectorXd p = probabilities(X, beta);
  const Eigen::VectorXd w = p.array() * (1.0 - p.array());
  const Eigen::MatrixXd info = X.transpose() * w.asDiagonal() * X;
  Eigen::VectorXd residual = y - p;
  if (penalty == Penalty::Firth) {
    // Firth's modified score, the gradient of l*: each residual gains h_i (½ − p_i), h the
    // diagonal of the hat matrix W^½ X I⁻¹ Xᵀ W^½.
    const Eigen::MatrixXd solved = info.ldlt().solve(X.transpose());  // I⁻¹ Xᵀ
    for (Eigen::Index i = 0; i < X.rows(); ++i) residual[i] += w[i] * X.row(i).dot(solved.col(i)) * (0.5 - p[i]);
  }
  const Eigen::VectorXd score = X.transpose() * residual;
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd infoFree(n, n);
  Eigen::VectorXd scoreFree(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    scoreFree[a] = score[free[a]];
    for (Eigen::Index b = 0; b < n; ++b) infoFree(a, b) = info(free[a], free[b]);
  }
  Eigen::VectorXd step = infoFree.ldlt().solve(scoreFree);
  Step out{beta, l, step.allFinite() ? step.cwiseAbs().maxCoeff() : NAN, false};
  if (!std::isfinite(out.size)) return out;
  if (out.size > kMaxStep) step *= kMaxStep / out.size;
  const double floor = l - 1e-12 * (1.0 + std::abs(l));
  for (int halving = 0; halving < 40; ++halving, step *= 0.5) {
    Eigen::VectorXd next = beta;
    for (Eigen::Index a = 0; a < n; ++a) next[free[a]] += step[a];
    const double lNext = logLikelihood(X, y, next, penalty);
    if (lNext >= floor) return {next, lNext, out.size, true};
  }
  return out;
}

std::vector<Eigen::Index> allColumns(const Eigen::MatrixXd& X) {
  std::vector<Eigen::Index> all(static_cast<std::size_t>(X.cols()));
  for (Eigen::Index j = 0; j < X.cols(); ++j) all[static_cast<std::size_t>(j)] = j;
  return all;
}

}  // namespace

LogisticFit fitLogistic(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, Penalty penalty, const std::vector<std::pair<int, double>>& fixed,
                        const Eigen::VectorXd* start) {
  LogisticFit fit;
  fit.beta = start ? *start : Eigen::VectorXd::Zero(X.cols());
  std::vector<Eigen::Index> free;
  for (const auto& [j, v] : fixed) fit.beta[j] = v;
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    if (std::none_of(fixed.begin(), fixed.end(), [&](const auto& f) { return f.first == j; })) free.push_back(j);
  fit.logLikelihood = logLikelihood(X, y, fit.beta, penalty);
  fit.converged = free.empty();
  for (fit.iterations = 1; !fit.converged && fit.iterations <= kMaxIterations; ++fit.iterations) {
    const Step step = newtonStep(X, y, fit.beta, fit.logLikelihood, penalty, free);
    if (!step.ascended) break;  // no ascent left at this precision
    fit.beta = step.beta;
    fit.logLikelihood = step.logLikelihood;
    fit.converged = step.size < kStepTolerance;
  }
  return fit;
}

ProfileInterval profileInterval(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const LogisticFit& fit, int j, Penalty penalty,
                                double reach) {
  const double estimate = fit.beta[j];
  // Wald's standard error sets the first step out; the profile's own deviance decides the bound.
  const Eigen::MatrixXd cov = information(X, fit.beta).ldlt().solve(Eigen::MatrixXd::Identity(X.cols(), X.cols()));
  const double se = std::sqrt(std::max(cov(j, j), 0.0));
  const double firstStep = std::isfinite(se) && se > 1e-6 ? std::min(se, reach / 4) : reach / 64;
  ProfileInterval out;
  for (const int side : {-1, 1}) {
    Eigen::VectorXd warm = fit.beta;
    const auto deviance = [&](double v) {
      const LogisticFit inner = fitLogistic(X, y, penalty, {{j, v}}, &warm);
      warm = inner.beta;
      return 2.0 * (fit.logLikelihood - inner.logLikelihood);
    };
    double inside = 0.0, step = firstStep, outside = NAN;
    while (step <= reach) {
      if (deviance(estimate + side * step) > kChiSquare95) {
        outside = step;
        break;
      }
      inside = step;
      step = std::min(2.0 * step, step < reach ? reach : 2.0 * reach);
    }
    double bound = estimate + side * reach;
    const bool open = std::isnan(outside);
    if (!open) {
      double a = inside, b = outside;
      while (b - a > 1e-7 * (1.0 + std::abs(estimate) + b)) {
        const double mid = 0.5 * (a + b);
        (deviance(estimate + side * mid) > kChiSquare95 ? b : a) = mid;
      }
      bound = estimate + side * 0.5 * (a + b);
    }
    if (side < 0) {
      out.low = bound;
      out.lowOpen = open;
    } else {
      out.high = bound;
      out.highOpen = open;
    }
  }
  return out;
}

namespace {

// Maximum likelihood iterated 60 times (or until it stops rising at double precision): the path
// along which, under separation, some coefficients grow by about one per iteration (Newton's
// steps tend to a constant size along a separating direction). Empty when it converges.
std::vector<Eigen::VectorXd> divergingPath(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const std::vector<Eigen::Index> all = allColumns(X);
  std::vector<Eigen::VectorXd> path{Eigen::VectorXd::Zero(X.cols())};
  double l = logLikelihood(X, y, path.back(), Penalty::None);
  while (path.size() <= 60) {
    const Step step = newtonStep(X, y, path.back(), l, Penalty::None, all);
    if (step.size < kStepTolerance) return {};  // converged: the estimate exists
    if (!step.ascended) break;
    path.push_back(step.beta);
    l = step.logLikelihood;
  }
  return path;
}

}  // namespace

std::vector<bool> separatedColumns(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  std::vector<bool> out(static_cast<std::size_t>(X.cols()), false);
  const std::vector<Eigen::VectorXd> path = divergingPath(X, y);
  if (path.empty()) return out;
  // A coefficient that drifts along the path is at infinity only if its own profile likelihood
  // keeps rising that way: under complete separation the others drift too, but any value of
  // theirs does as well (their profile is flat), and a coefficient with a finite estimate has a
  // profile that falls. Compared at 10 and 20 (log-odds per unit of a standardised column).
  const Eigen::VectorXd drift = path.back() - path[path.size() / 2];
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    if (std::abs(drift[j]) <= 1.0) continue;
    const double side = drift[j] > 0 ? 1.0 : -1.0;
    const double near = fitLogistic(X, y, Penalty::None, {{static_cast<int>(j), 10.0 * side}}).logLikelihood;
    const double far = fitLogistic(X, y, Penalty::None, {{static_cast<int>(j), 20.0 * side}}).logLikelihood;
    out[static_cast<std::size_t>(j)] = far > near + 1e-9;
  }
  return out;
}

}  // namespace panelsim::study
