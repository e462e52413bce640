#include "physics/current.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace panelsim;

namespace {

model::CurrentSpec still() { return {}; }
model::CurrentSpec constant() {
  model::CurrentSpec c;
  c.model = model::CurrentModel::Constant;
  c.speed = 0.4;
  c.heading = 0.7;
  c.elevation = 0.1;
  return c;
}
model::CurrentSpec gaussMarkov() {
  model::CurrentSpec c;
  c.model = model::CurrentModel::GaussMarkov;
  c.gmSpeed = {0.3, 0.08, 0.2, 0.0, 0.8};
  c.gmHeading = {1.2, 0.15, 0.1, 0.6, 1.8};
  return c;
}
model::CurrentSpec tidal() {
  model::CurrentSpec c = constant();
  c.harmonics.push_back({0.05, 40.0, 0.3, 0.0, 0.0});
  c.harmonics.push_back({0.02, 7.0, 0.0, 1.5, 0.2});
  return c;
}

struct Case {
  const char* name;
  model::CurrentSpec spec;
};

}  // namespace

// The conformance test every current model passes (OMPL's PlannerTest idea): finite values, the
// same sequence for the same seed whatever else happens, bounded speed, and nothing moving in
// still water.
class CurrentConformance : public ::testing::TestWithParam<Case> {};

TEST_P(CurrentConformance, IsDeterministicFiniteAndBounded) {
  const model::CurrentSpec& spec = GetParam().spec;
  physics::Current a(spec, 42), b(spec, 42);
  double bound = spec.model == model::CurrentModel::Constant ? spec.speed : spec.model == model::CurrentModel::GaussMarkov ? spec.gmSpeed.max : 0.0;
  for (const auto& h : spec.harmonics) bound += h.amplitude;
  for (int i = 0; i < 20000; ++i) {
    const core::Vec3 va = a.step(1e-3), vb = b.step(1e-3);
    ASSERT_TRUE(va.allFinite());
    ASSERT_EQ(va, vb) << "step " << i;  // bit-identical
    ASSERT_LE(va.norm(), bound + 1e-12);
  }
  EXPECT_NEAR(a.time(), 20.0, 1e-9);
  if (spec.model == model::CurrentModel::None && spec.harmonics.empty()) {
    EXPECT_EQ(a.velocity(), core::Vec3::Zero());
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CurrentConformance,
                         ::testing::Values(Case{"none", still()}, Case{"constant", constant()}, Case{"gauss_markov", gaussMarkov()},
                                           Case{"harmonics", tidal()}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(Current, ConstantFlowsAlongItsHeadingAndElevation) {
  physics::Current c(constant(), 1);
  const core::Vec3 v = c.step(0.01);
  EXPECT_NEAR(v.norm(), 0.4, 1e-12);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), 0.7, 1e-12);
  EXPECT_NEAR(std::asin(v.z() / v.norm()), 0.1, 1e-12);
}

TEST(Current, DifferentSeedsGiveDifferentGusts) {
  physics::Current a(gaussMarkov(), 1), b(gaussMarkov(), 2);
  for (int i = 0; i < 100; ++i) {
    a.step(1e-3);
    b.step(1e-3);
  }
  EXPECT_NE(a.velocity(), b.velocity());
}

TEST(GaussMarkov, ALongRunHasTheConfiguredMeanSpreadAndCorrelationTime) {
  // Wide clamps, so the process is the unclamped one; 20,000 correlation times of samples.
  const model::GaussMarkovSpec spec{0.3, 0.08, 0.5, -10.0, 10.0};
  physics::GaussMarkov gm(spec);
  core::RandomStream rng(2024, "test");
  const double dt = 0.01;
  const int n = 4'000'000;  // 40,000 s
  std::vector<float> x(n);
  for (int i = 0; i < n; ++i) x[i] = static_cast<float>(gm.step(dt, rng));
  double mean = 0.0;
  for (float v : x) mean += v;
  mean /= n;
  double var = 0.0;
  for (float v : x) var += (v - mean) * (v - mean);
  var /= n;
  // Autocorrelation at one correlation time (1/mu = 2 s = 200 samples) should be e^-1.
  const int lag = static_cast<int>(std::lround(1.0 / spec.mu / dt));
  double cov = 0.0;
  for (int i = 0; i + lag < n; ++i) cov += (x[i] - mean) * (x[i + lag] - mean);
  cov /= (n - lag);
  // Standard errors: the mean of N/(2τ) effectively independent samples, etc.
  EXPECT_NEAR(mean, spec.mean, 0.005);
  EXPECT_NEAR(std::sqrt(var), spec.sigma, 0.08 * 0.03);
  EXPECT_NEAR(cov / var, std::exp(-1.0), 0.02);
}

TEST(GaussMarkov, StaysWithinItsClamp) {
  const model::GaussMarkovSpec spec{0.3, 0.2, 1.0, 0.2, 0.35};
  physics::GaussMarkov gm(spec);
  core::RandomStream rng(5);
  for (int i = 0; i < 100000; ++i) {
    const double v = gm.step(1e-2, rng);
    ASSERT_GE(v, 0.2);
    ASSERT_LE(v, 0.35);
  }
}
