#include "study/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace panelsim::study;

TEST(Wilson, KnownValues) {
  // Reference values of the Wilson score interval at 95% (z = 1.95996).
  const Interval a = wilson(0, 10);
  EXPECT_NEAR(a.low, 0.0, 1e-12);
  EXPECT_NEAR(a.high, 0.27753, 1e-5);
  const Interval b = wilson(5, 10);
  EXPECT_NEAR(b.low, 0.23659, 1e-5);
  EXPECT_NEAR(b.high, 0.76341, 1e-5);
  const Interval c = wilson(10, 10);
  EXPECT_NEAR(c.low, 0.72247, 1e-5);
  EXPECT_NEAR(c.high, 1.0, 1e-12);
  const Interval d = wilson(81, 100);
  EXPECT_NEAR(d.low, 0.72221, 1e-5);
  EXPECT_NEAR(d.high, 0.87485, 1e-5);
  const Interval none = wilson(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Quantile, Interpolates) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9), 9.1);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}
