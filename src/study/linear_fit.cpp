#include "study/linear_fit.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace panelsim::study {

LinearFit fitLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const Eigen::MatrixXd xtxInverse = (X.transpose() * X).ldlt().solve(Eigen::MatrixXd::Identity(X.cols(), X.cols()));
  LinearFit fit;
  fit.beta = X.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd residual = y - X * fit.beta;
  // HC3: each squared residual inflated by 1 / (1 − h_i)², h the leverage. A trial of leverage 1
  // (the only one at a level) is fitted exactly: its weight is infinite, and so is the error of
  // every coefficient it moves; it is left out of the sum and those errors set after.
  Eigen::VectorXd weight(X.rows());
  std::vector<Eigen::Index> pinned;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const double h = X.row(i) * xtxInverse * X.row(i).transpose();
    const bool exact = 1.0 - h < 1e-10;
    if (exact) pinned.push_back(i);
    weight[i] = exact ? 0.0 : residual[i] * residual[i] / ((1.0 - h) * (1.0 - h));
  }
  const Eigen::MatrixXd cov = xtxInverse * X.transpose() * weight.asDiagonal() * X * xtxInverse;
  fit.standardError = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (const Eigen::Index i : pinned) {
    const Eigen::VectorXd influence = xtxInverse * X.row(i).transpose();
    for (Eigen::Index j = 0; j < X.cols(); ++j)
      if (std::abs(influence[j]) > 1e-9) fit.standardError[j] = std::numeric_limits<double>::infinity();
  }
  return fit;
}

}  // namespace panelsim::study
