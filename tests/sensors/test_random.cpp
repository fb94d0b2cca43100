#include <gtest/gtest.h>

#include <set>

#include "sensors/random.h"

namespace rocketsim::sensors {
namespace {

TEST(Random, SplitMix64KnownValue) {
  // First output of the reference splitmix64 generator seeded with 0.
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Random, EngineIsStandardMt19937_64) {
  // C++ standard [rand.predef]: the 10000th output of a default-seeded
  // mt19937_64 is 9981545732273789042.
  Rng rng(5489u);
  for (int i = 0; i < 9999; ++i) rng.engine()();
  EXPECT_EQ(rng.engine()(), 9981545732273789042ULL);
}

TEST(Random, DeriveSeedDeterministicAndDistinct) {
  EXPECT_EQ(DeriveSeed(42, 1, 2), DeriveSeed(42, 1, 2));
  EXPECT_NE(DeriveSeed(42, 1, 2), DeriveSeed(42, 2, 1));
  EXPECT_NE(DeriveSeed(42, 1, 0), DeriveSeed(43, 1, 0));
  EXPECT_EQ(DeriveSeed(42, 7), DeriveSeed(42, 7, 0));
  std::set<uint64_t> seen;
  for (uint64_t base = 0; base < 4; ++base)
    for (uint64_t a = 0; a < 50; ++a)
      for (uint64_t b = 0; b < 50; ++b) seen.insert(DeriveSeed(base, a, b));
  EXPECT_EQ(seen.size(), 4u * 50u * 50u);
}

TEST(Random, SameSeedSameSequenceOtherSeedDiffers) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    differs |= x != c.Normal();
    const double u = a.Uniform();
    EXPECT_EQ(u, b.Uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    c.Uniform();
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace rocketsim::sensors
