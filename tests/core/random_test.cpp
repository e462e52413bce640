#include "core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

using panelsim::core::RandomStream;
using panelsim::core::streamSeed;

TEST(RandomStream, SameSeedSameNumbers) {
  RandomStream a(42, "encoder"), b(42, "encoder");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(RandomStream, NamedStreamsDiffer) {
  EXPECT_NE(streamSeed(42, "encoder"), streamSeed(42, "camera"));
  EXPECT_NE(streamSeed(42, "encoder"), streamSeed(43, "encoder"));
}

TEST(RandomStream, FixedValuesAcrossBuilds) {
  // The generator is ours, not <random>'s: these numbers must never change, or old studies
  // stop reproducing.
  RandomStream r(12345);
  EXPECT_EQ(r.next(), 13720838825685603483ULL);
  EXPECT_EQ(RandomStream(12345, "camera").next(), RandomStream(streamSeed(12345, "camera")).next());
}

TEST(RandomStream, UniformAndNormalMoments) {
  RandomStream r(7, "moments");
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
}
