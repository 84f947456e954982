#include "core/portable_math.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/rng.hpp"

namespace boidloop {
namespace {

// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulps(double a, double b) {
  const auto ia = std::bit_cast<std::int64_t>(a), ib = std::bit_cast<std::int64_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(PortableMath, ExpIsWithinTwoUlpOfLibm) {
  std::int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double x = -700 + 1400 * rng::uniform(7, 0, k);
    worst = std::max(worst, ulps(pmath::exp(x), std::exp(x)));
  }
  // The range the forces use: -r/d in (-3, 0].
  for (int k = 0; k < 200000; ++k) {
    const double x = -3 * rng::uniform(7, 1, k);
    worst = std::max(worst, ulps(pmath::exp(x), std::exp(x)));
  }
  EXPECT_LE(worst, 2);
}

TEST(PortableMath, ExpSpecialValues) {
  EXPECT_EQ(pmath::exp(0.0), 1.0);
  EXPECT_EQ(pmath::exp(-0.0), 1.0);
  EXPECT_EQ(pmath::exp(-1000.0), 0.0);
  EXPECT_TRUE(std::isinf(pmath::exp(1000.0)));
  EXPECT_TRUE(std::isnan(pmath::exp(std::nan(""))));
  EXPECT_EQ(pmath::exp(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_LE(ulps(pmath::exp(1.0), 2.718281828459045), 1);
  // Subnormal results stay close in absolute terms.
  EXPECT_NEAR(pmath::exp(-740.0) / std::exp(-740.0), 1.0, 1e-3);
}

TEST(PortableMath, SinCosAreWithinTwoUlpOfLibm) {
  std::int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double x = -20 + 40 * rng::uniform(9, 0, k);
    double s, c;
    pmath::sincos(x, s, c);
    // Compare away from zeros, where ulp distance is not meaningful.
    if (std::fabs(std::sin(x)) > 1e-3) worst = std::max(worst, ulps(s, std::sin(x)));
    if (std::fabs(std::cos(x)) > 1e-3) worst = std::max(worst, ulps(c, std::cos(x)));
    EXPECT_NEAR(s, std::sin(x), 1e-15);
    EXPECT_NEAR(c, std::cos(x), 1e-15);
  }
  EXPECT_LE(worst, 2);
}

}  // namespace
}  // namespace boidloop
