#pragma once
// Fixed data for the regression tests and statsmodels' fits of it (tests/study/regression_reference.py,
// run with Debian's python3 and python3-statsmodels, which scripts/setup.sh installs).
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/random.hpp"
#include "study/study_support.hpp"

namespace panelsim::test {

struct RegressionData {
  Eigen::MatrixXd X;  // intercept, x1 (uniform), x2 (0/1)
  Eigen::VectorXd y;  // logistic in x1 and x2
  Eigen::VectorXd z;  // linear in x1 and x2, its noise growing with |x1|
};

inline RegressionData regressionData() {
  constexpr int n = 80;
  core::RandomStream rng(20261216, "regression data");
  RegressionData d{Eigen::MatrixXd(n, 3), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const double x1 = rng.uniform(-1.0, 2.0), x2 = rng.uniform() < 0.4 ? 1.0 : 0.0;
    d.X.row(i) << 1.0, x1, x2;
    d.y[i] = rng.uniform() < 1.0 / (1.0 + std::exp(-(-0.5 + 1.3 * x1 - 0.9 * x2))) ? 1.0 : 0.0;
    d.z[i] = 2.0 + 0.7 * x1 + 1.5 * x2 + rng.normal(0.0, 0.5 + std::abs(x1));
  }
  return d;
}

// statsmodels' (and scipy's) fits of regressionData(), as regression_reference.py prints them;
// made once per test binary (statsmodels takes seconds to import).
inline nlohmann::json runReference() {
  const RegressionData d = regressionData();
  const auto dir = freshDir("regression_reference");
  {
    std::ofstream csv(dir / "data.csv");
    csv.precision(17);
    csv << "x1,x2,y,z\n";
    for (Eigen::Index i = 0; i < d.X.rows(); ++i) csv << d.X(i, 1) << "," << d.X(i, 2) << "," << d.y[i] << "," << d.z[i] << "\n";
  }
  const std::string command =
      "/usr/bin/python3 '" + (sourceDir() / "tests" / "study" / "regression_reference.py").string() + "' '" + (dir / "data.csv").string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return nlohmann::json::parse(out, nullptr, false);
}

inline const nlohmann::json& referenceFits() {
  static const nlohmann::json fits = runReference();
  return fits;
}

}  // namespace panelsim::test
