#include <gtest/gtest.h>

#include <random>

#include "tb3_fsr/uniform_random.h"

namespace tb3_fsr {
namespace {

TEST(UniformRandom, FixedByTheSeedAndInRange) {
  // mt19937_64's 10000th output is fixed by the C++ standard: the sequence (and every seeded sample) is
  // the same with every standard library.
  std::mt19937_64 reference;
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);
  UniformRandom a(5), b(5), c(6);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double u = a.unit();
    EXPECT_EQ(u, b.unit());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    differs = differs || u != c.unit();
    const double v = a.uniform(-2.0, 3.0);
    b.uniform(-2.0, 3.0);
    c.uniform(-2.0, 3.0);
    EXPECT_GE(v, -2.0);
    EXPECT_LT(v, 3.0);
  }
  EXPECT_TRUE(differs);
  int heads = 0;
  for (int i = 0; i < 10000; ++i) heads += a.chance(0.3) ? 1 : 0;
  EXPECT_NEAR(heads / 10000.0, 0.3, 0.02);
  EXPECT_FALSE(a.chance(0.0));
  EXPECT_TRUE(a.chance(1.0));
}

}  // namespace
}  // namespace tb3_fsr
