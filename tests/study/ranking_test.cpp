#include "study/ranking.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"

using namespace panelsim;

namespace {

// 120 trials: success falls with `load` (numeric) and drops at level "high" of `mode`; `noise`
// (numeric) and `colour` (a choice) do nothing.
struct Synthetic {
  std::vector<study::FactorColumn> factors{{"noise", true, {}}, {"load", true, {}}, {"colour", false, {}}, {"mode", false, {}}};
  std::vector<std::optional<double>> success, error;
};

Synthetic synthetic(bool deterministic) {
  core::RandomStream rng(5, "ranking test");
  Synthetic s;
  for (int i = 0; i < 120; ++i) {
    const double load = rng.uniform(0.0, 10.0), noise = rng.uniform(-1.0, 1.0);
    const std::string colour = rng.uniform() < 0.5 ? "red" : "blue";
    const std::string mode = i % 3 == 0 ? "low" : i % 3 == 1 ? "mid" : "high";
    s.factors[0].values.push_back(core::formatNumber(noise));
    s.factors[1].values.push_back(core::formatNumber(load));
    s.factors[2].values.push_back(colour);
    s.factors[3].values.push_back(mode);
    const double eta = 4.0 - 0.8 * load - (mode == "high" ? 1.5 : 0.0);
    const bool ok = deterministic ? load < 5.0 : rng.uniform() < 1.0 / (1.0 + std::exp(-eta));
    s.success.push_back(ok ? 1.0 : 0.0);
    s.error.push_back(i % 7 == 0 ? std::nullopt : std::optional<double>(0.004 + 0.001 * load + rng.normal(0.0, 0.002)));
  }
  return s;
}

const study::FactorEffect& named(const study::Ranking& r, const std::string& factor) {
  for (const auto& f : r.factors)
    if (f.factor == factor) return f;
  throw std::runtime_error("no " + factor);
}

bool containsZero(const study::FactorEffect& f) {
  for (const auto& e : f.effects)
    if (!(e.low <= 0.0 && 0.0 <= e.high)) return false;
  return true;
}

}  // namespace

TEST(Ranking, TheFactorThatDecidesComesFirstAndTheIdleOnesContainZero) {
  const Synthetic s = synthetic(false);
  const study::Ranking r = study::rankFactors("valve", study::Response::Success, s.factors, s.success);
  ASSERT_TRUE(r.note.empty()) << r.note;
  ASSERT_EQ(r.factors.size(), 4u);
  EXPECT_EQ(r.factors[0].factor, "load");
  EXPECT_LT(r.factors[0].effects[0].high, 0.0);
  // Two SD of a uniform over [0, 10] is about 5.8: the effect is about −0.8 per unit times that.
  EXPECT_NEAR(r.factors[0].twoSd, 2 * 10 / std::sqrt(12.0), 0.8);
  EXPECT_NEAR(r.factors[0].effects[0].estimate, -0.8 * r.factors[0].twoSd, 2.0);
  const study::FactorEffect& mode = named(r, "mode");
  EXPECT_EQ(mode.reference, "low");  // trial 0's level
  ASSERT_EQ(mode.effects.size(), 2u);
  EXPECT_EQ(mode.effects[0].level, "mid");
  EXPECT_EQ(mode.effects[1].level, "high");
  EXPECT_LT(mode.effects[1].estimate, mode.effects[0].estimate);
  EXPECT_TRUE(containsZero(named(r, "noise")));
  EXPECT_TRUE(containsZero(named(r, "colour")));
  for (const auto& f : r.factors)
    for (const auto& e : f.effects) EXPECT_FALSE(e.separated) << f.factor;
}

TEST(Ranking, ASeparatingFactorIsFlaggedWithAFiniteEstimate) {
  const Synthetic s = synthetic(true);
  const study::Ranking r = study::rankFactors("valve", study::Response::Success, s.factors, s.success);
  ASSERT_EQ(r.factors[0].factor, "load");
  const study::Effect& e = r.factors[0].effects[0];
  EXPECT_TRUE(e.separated);
  EXPECT_TRUE(std::isfinite(e.estimate));
  EXPECT_LT(e.high, 0.0) << "the data bound it away from zero";
}

TEST(Ranking, TargetErrorInMillimetres) {
  const Synthetic s = synthetic(false);
  const study::Ranking r = study::rankFactors("valve", study::Response::TargetError, s.factors, s.error);
  EXPECT_EQ(r.trials, 120 - 18);
  ASSERT_EQ(r.factors[0].factor, "load");
  // 1 mm per unit of load, over two SD.
  EXPECT_NEAR(r.factors[0].effects[0].estimate, r.factors[0].twoSd, 0.6);
  EXPECT_TRUE(containsZero(named(r, "noise")));
}

TEST(Ranking, NoFitWithoutVariationAndAliasedFactorsSaidSo) {
  Synthetic s = synthetic(false);
  std::vector<std::optional<double>> all(s.success.size(), 1.0);
  EXPECT_NE(study::rankFactors("valve", study::Response::Success, s.factors, all).note.find("every trial succeeded"), std::string::npos);
  // A factor varied in step with another: the second is not estimable.
  s.factors.push_back({"load_again", true, s.factors[1].values});
  const study::Ranking r = study::rankFactors("valve", study::Response::Success, s.factors, s.success);
  EXPECT_TRUE(named(r, "load_again").effects[0].aliased);
  EXPECT_FALSE(named(r, "load").effects[0].aliased);
}
