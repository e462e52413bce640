#include "core/csv.hpp"

#include <gtest/gtest.h>

using panelsim::core::csvField;

TEST(Csv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvField("RRTConnect"), "RRTConnect");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("valve: initial → pre_manipulation"), "valve: initial → pre_manipulation");
  EXPECT_EQ(csvField("threw: a, b"), "\"threw: a, b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two lines\"");
}
