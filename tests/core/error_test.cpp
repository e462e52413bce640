#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace panelsim;

TEST(FormatNumber, TheShortestFormThatReadsBackWrittenOutInTheUsualRange) {
  EXPECT_EQ(core::formatNumber(0.1), "0.1");
  EXPECT_EQ(core::formatNumber(80), "80");  // %g at one digit would say 8e+01
  EXPECT_EQ(core::formatNumber(-80), "-80");
  EXPECT_EQ(core::formatNumber(1500), "1500");
  EXPECT_EQ(core::formatNumber(20), "20");
  EXPECT_EQ(core::formatNumber(0.00012), "0.00012");
  EXPECT_EQ(core::formatNumber(1e-06), "1e-06");
  EXPECT_EQ(core::formatNumber(1e20), "1e+20");
  EXPECT_EQ(core::formatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(core::formatNumber(NAN), "nan");
  for (const double v : {123456.789, 1e14 + 0.5, 2.5e-05, 999999999999999.0, -3.0e7})
    EXPECT_EQ(std::strtod(core::formatNumber(v).c_str(), nullptr), v) << core::formatNumber(v);
}

TEST(InputError, LocatedKeyPathAndReason) {
  const core::InputError e({"w.yaml", 12}, "panel.valve.friction", "must be >= 0");
  EXPECT_STREQ(e.what(), "w.yaml:12: panel.valve.friction: must be >= 0");
  EXPECT_EQ(e.keyPath(), "panel.valve.friction");
  EXPECT_EQ(e.reason(), "must be >= 0");
  EXPECT_STREQ(core::InputError("no file").what(), "no file");
}
