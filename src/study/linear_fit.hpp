#pragma once
// Ordinary least squares on Eigen with heteroscedasticity-consistent (HC3, MacKinnon and White
// 1985) standard errors: a study's errors spread more where they are larger (the controller off,
// a large offset), which plain OLS standard errors would ignore. Intervals are normal, ±1.96 se,
// as statsmodels gives them for a robust covariance (tested against it on fixed data).
#include <Eigen/Dense>

namespace panelsim::study {

struct LinearFit {
  Eigen::VectorXd beta;
  Eigen::VectorXd standardError;  // HC3; +∞ for a coefficient resting on a single trial (leverage 1)
};

// X holds the intercept column if the model has one; X must have full column rank.
LinearFit fitLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y);

}  // namespace panelsim::study
