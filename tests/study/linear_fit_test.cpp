#include "study/linear_fit.hpp"

#include <gtest/gtest.h>

#include "study/regression_support.hpp"

using namespace panelsim;

TEST(LinearFit, LeastSquaresWithHC3MatchesStatsmodels) {
  const nlohmann::json& reference = test::referenceFits();
  ASSERT_FALSE(reference.is_discarded()) << "tests/study/regression_reference.py printed no JSON: is python3-statsmodels installed?";
  const test::RegressionData d = test::regressionData();
  const study::LinearFit fit = study::fitLeastSquares(d.X, d.z);
  const auto& ols = reference["ols_hc3"];
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(fit.beta[j], ols["params"][j].get<double>(), 1e-9) << "coefficient " << j;
    EXPECT_NEAR(fit.standardError[j], ols["bse"][j].get<double>(), 1e-9) << "standard error " << j;
    // statsmodels' robust intervals are normal: the ranking's ±1.96 se.
    EXPECT_NEAR(fit.beta[j] - 1.959963984540054 * fit.standardError[j], ols["ci95"][j][0].get<double>(), 1e-8);
  }
}

TEST(LinearFit, ACoefficientRestingOnOneTrialHasNoFiniteError) {
  // Four trials at level a, one at level b: b's effect is that one trial's value, known exactly
  // and with nothing to say how it would vary.
  Eigen::MatrixXd X(5, 2);
  X << 1, 0, 1, 0, 1, 0, 1, 0, 1, 1;
  Eigen::VectorXd y(5);
  y << 1.0, 2.0, 3.0, 2.0, 7.0;
  const study::LinearFit fit = study::fitLeastSquares(X, y);
  EXPECT_NEAR(fit.beta[1], 5.0, 1e-12);
  EXPECT_TRUE(std::isinf(fit.standardError[1]));
  EXPECT_TRUE(std::isfinite(fit.standardError[0]));
}
