#pragma once
// Logistic regression, P(y = 1) = 1 / (1 + exp(−Xβ)), fitted by Newton–Raphson on Eigen, by
// maximum likelihood or by Firth's penalised likelihood (Firth 1993; Heinze & Schemper 2002, as
// R's logistf does it): l*(β) = l(β) + ½ log det I(β), I = XᵀWX. The penalty keeps estimates
// finite under separation (one factor, or a combination, predicting every outcome of some trials,
// e.g. "VKC off fails every trial from 1°"), where the maximum-likelihood estimate is infinite.
// Intervals are profile (penalised) likelihood intervals, which stay honest there, unlike Wald's.
// Tested against statsmodels (maximum likelihood) and scipy (the penalised optimum) on fixed data.
#include <Eigen/Dense>
#include <utility>
#include <vector>

namespace panelsim::study {

enum class Penalty { None, Firth };

struct LogisticFit {
  Eigen::VectorXd beta;
  double logLikelihood = 0.0;  // penalised under Firth
  bool converged = false;
  int iterations = 0;
};

// The (penalised) log-likelihood of y (0 or 1 per row) at β; −∞ where the penalty's information
// matrix is singular.
double logLikelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& beta, Penalty penalty);

// Fisher information XᵀWX at β, W = diag(p(1 − p)); its inverse is the Wald covariance.
Eigen::MatrixXd information(const Eigen::MatrixXd& X, const Eigen::VectorXd& beta);

// Maximises the (penalised) log-likelihood; X holds the intercept column if the model has one.
// Coefficients named in `fixed` (column, value) are held there: the profile likelihood's inner fit.
// Newton steps (the modified score under Firth) are capped at 5 and halved until l* does not drop.
LogisticFit fitLogistic(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, Penalty penalty,
                        const std::vector<std::pair<int, double>>& fixed = {}, const Eigen::VectorXd* start = nullptr);

// χ²₁'s 0.95 quantile: a profile likelihood 95% interval is where the deviance stays below it.
constexpr double kChiSquare95 = 3.841458820694124;

struct ProfileInterval {
  double low = 0.0, high = 0.0;
  bool lowOpen = false, highOpen = false;  // no bound within `reach` of the estimate
};

// The 95% profile (penalised) likelihood interval of coefficient j around `fit`: the values v with
// 2 (l*(β̂) − max over β with βj = v of l*(β)) ≤ kChiSquare95, searched up to `reach` either side.
ProfileInterval profileInterval(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const LogisticFit& fit, int j, Penalty penalty,
                                double reach);

// Which columns' maximum-likelihood coefficients are infinite: separation (Albert and Anderson
// 1984, some outcomes predicted perfectly), detected as Lesaffre and Albert (1989) do, by
// iterating maximum likelihood on and watching which coefficients keep growing, each confirmed by
// its own profile likelihood still rising that way. All false when the estimate exists. Columns
// should be on comparable scales (the ranking's standardised design).
std::vector<bool> separatedColumns(const Eigen::MatrixXd& X, const Eigen::VectorXd& y);

}  // namespace panelsim::study
