#include "study/logistic.hpp"

#include <gtest/gtest.h>

#include "study/regression_support.hpp"

using namespace panelsim;

TEST(Logistic, MaximumLikelihoodMatchesStatsmodelsAndFirthThePenalisedOptimum) {
  const nlohmann::json& reference = test::referenceFits();
  ASSERT_FALSE(reference.is_discarded()) << "tests/study/regression_reference.py printed no JSON: is python3-statsmodels installed "
                                            "(scripts/setup.sh)?";
  const test::RegressionData d = test::regressionData();

  const study::LogisticFit ml = study::fitLogistic(d.X, d.y, study::Penalty::None);
  ASSERT_TRUE(ml.converged);
  const auto& logit = reference["logit"];
  EXPECT_NEAR(ml.logLikelihood, logit["llf"].get<double>(), 1e-8);
  const Eigen::MatrixXd cov = study::information(d.X, ml.beta).inverse();
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(ml.beta[j], logit["params"][j].get<double>(), 1e-6) << "coefficient " << j;
    EXPECT_NEAR(std::sqrt(cov(j, j)), logit["bse"][j].get<double>(), 1e-6) << "standard error " << j;
  }

  const study::LogisticFit fit = study::fitLogistic(d.X, d.y, study::Penalty::Firth);
  ASSERT_TRUE(fit.converged);
  const auto& firth = reference["firth"];
  EXPECT_NEAR(fit.logLikelihood, firth["llf"].get<double>(), 1e-8);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(fit.beta[j], firth["params"][j].get<double>(), 1e-5) << "coefficient " << j;
  for (int j = 1; j < 3; ++j) EXPECT_LT(std::abs(fit.beta[j]), std::abs(ml.beta[j])) << "Firth shrinks toward zero";
  const study::ProfileInterval ci = study::profileInterval(d.X, d.y, fit, 1, study::Penalty::Firth, 30.0);
  ASSERT_FALSE(ci.lowOpen || ci.highOpen);
  EXPECT_NEAR(ci.low, firth["profile_x1"][0].get<double>(), 1e-5);
  EXPECT_NEAR(ci.high, firth["profile_x1"][1].get<double>(), 1e-5);
}

TEST(Logistic, SeparationIsDetectedAndFirthStaysFinite) {
  const test::RegressionData d = test::regressionData();
  EXPECT_EQ(study::separatedColumns(d.X, d.y), std::vector<bool>(3, false)) << "the logistic outcome is not separated";

  // Complete separation: x1 > 0.5 decides every outcome.
  Eigen::VectorXd complete(d.y.size());
  for (Eigen::Index i = 0; i < complete.size(); ++i) complete[i] = d.X(i, 1) > 0.5 ? 1.0 : 0.0;
  const std::vector<bool> completeColumns = study::separatedColumns(d.X, complete);
  EXPECT_TRUE(completeColumns[1]) << "x1 separates the outcomes (with the intercept: x1 > 0.5)";
  EXPECT_FALSE(completeColumns[2]) << "x2 does not, though its coefficient drifts too";
  const study::LogisticFit fit = study::fitLogistic(d.X, complete, study::Penalty::Firth);
  ASSERT_TRUE(fit.converged);
  EXPECT_GT(fit.beta[1], 2.0);
  EXPECT_LT(fit.beta[1], 30.0);
  const study::ProfileInterval ci = study::profileInterval(d.X, complete, fit, 1, study::Penalty::Firth, 30.0);
  EXPECT_FALSE(ci.lowOpen);
  EXPECT_GT(ci.low, 0.0) << "the data bound the effect away from zero";

  // Quasi-complete separation: no trial with x2 = 1 succeeds; x1 still has a finite estimate.
  Eigen::VectorXd quasi = d.y;
  for (Eigen::Index i = 0; i < quasi.size(); ++i)
    if (d.X(i, 2) == 1.0) quasi[i] = 0.0;
  EXPECT_EQ(study::separatedColumns(d.X, quasi), (std::vector<bool>{false, false, true}));
  const study::LogisticFit quasiFit = study::fitLogistic(d.X, quasi, study::Penalty::Firth);
  ASSERT_TRUE(quasiFit.converged);
  EXPECT_LT(quasiFit.beta[2], -1.0);
  EXPECT_GT(quasiFit.beta[2], -30.0);
}
