#include "study/factor_value.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace panelsim;

TEST(FactorValue, NumbersDegreesAndWords) {
  EXPECT_EQ(study::numberOf("0.5"), 0.5);
  EXPECT_EQ(study::numberOf("-3"), -3.0);
  EXPECT_NEAR(*study::numberOf("10deg"), 10 * M_PI / 180, 1e-15);
  EXPECT_FALSE(study::numberOf("true"));
  EXPECT_FALSE(study::numberOf("2 m"));
  EXPECT_FALSE(study::numberOf(""));
}
