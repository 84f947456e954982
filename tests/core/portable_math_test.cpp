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

// Distance in units in the last place between two finite positive floats.
int ulps_single(float a, float b) {
  const auto ia = std::bit_cast<std::int32_t>(a), ib = std::bit_cast<std::int32_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(PortableMath, ExpNegativeSingleIsWithinTwoUlpAndTheVectorGivesTheScalarBits) {
  int worst = 0, differ = 0;
  for (int k = 0; k < 200000; k += 8) {
    v8f x;
    for (int l = 0; l < 8; ++l) {
      // Half the samples in (-80, 0], half in the repel law's range (-2, 0].
      const double u = rng::uniform(8, 0, k + l);
      x[l] = static_cast<float>(k % 16 == 0 ? -80 * u : -2 * u);
    }
    const v8f e = pmath::exp_negative_single(x);
    for (int l = 0; l < 8; ++l) {
      const float exact = static_cast<float>(std::exp(static_cast<double>(x[l])));
      worst = std::max(worst, ulps_single(pmath::exp_negative_single(x[l]), exact));
      differ += std::bit_cast<std::int32_t>(e[l]) !=
                std::bit_cast<std::int32_t>(pmath::exp_negative_single(x[l]));
    }
  }
  EXPECT_LE(worst, 2);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(pmath::exp_negative_single(0.0f), 1.0f);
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

// ln x against libm over the decades the Box-Muller draws reach (2^-52 .. 1) and beyond, near 1,
// at powers of two and among the subnormals.
TEST(PortableMath, LogIsWithinTwoUlpOfLibm) {
  std::int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double u = rng::uniform(7, 0, k);
    const double x = std::ldexp(0.5 + u, -60 + k % 120);
    worst = std::max(worst, ulps(pmath::log(x), std::log(x)));
    const double near1 = 1.0 + (u - 0.5) * 1e-3;
    if (near1 != 1.0) worst = std::max(worst, ulps(pmath::log(near1), std::log(near1)));
    const double sub = std::ldexp(0.5 + u, -1060);
    worst = std::max(worst, ulps(pmath::log(sub), std::log(sub)));
  }
  EXPECT_LE(worst, 2);
  EXPECT_EQ(pmath::log(1.0), 0.0);
  for (int e = -1074; e <= 1023; e += 7)
    EXPECT_LE(ulps(pmath::log(std::ldexp(1.0, e)), std::log(std::ldexp(1.0, e))), 1) << e;
  EXPECT_EQ(pmath::log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(pmath::log(-1.0)));
}

// The branch-free ln of four lanes gives lane by lane the bits of the scalar template and of
// pmath::log, over the decades of the Box-Muller draws (2^-52 .. 1) and beyond.
TEST(PortableMath, LogNormalOfFourLanesGivesTheBitsOfLog) {
  int differ = 0;
  for (int k = 0; k < 100000; k += 4) {
    v4d x;
    for (int l = 0; l < 4; ++l)
      x[l] = std::ldexp(0.5 + rng::uniform(6, 0, k + l), -60 + (k + l) % 120);
    const v4d lx = pmath::log_normal(x);
    for (int l = 0; l < 4; ++l) {
      differ +=
          std::bit_cast<std::uint64_t>(lx[l]) != std::bit_cast<std::uint64_t>(pmath::log(x[l]));
      differ += pmath::log_normal(x[l]) != pmath::log(x[l]);
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(pmath::log_normal(1.0), 0.0);
}

// The branch-free sin and cos: within 2 ulp of libm over the angles of the rotational noise (and
// far beyond), the four lanes giving the scalar's bits, and sin^2 + cos^2 = 1 to a few ulp (the
// rounding of the squares).
TEST(PortableMath, SinCosLanesAreWithinTwoUlpOfLibmAndTheLanesGiveTheScalarBits) {
  std::int64_t worst = 0;
  int differ = 0;
  for (int k = 0; k < 200000; k += 4) {
    v4d x;
    for (int l = 0; l < 4; ++l) x[l] = (k % 8 == 0 ? 2e3 : 2.0) * (rng::uniform(9, 1, k + l) - 0.5);
    v4d s, c;
    pmath::sincos_lanes(x, s, c);
    for (int l = 0; l < 4; ++l) {
      double s1, c1;
      pmath::sincos_lanes(x[l], s1, c1);
      differ += s1 != s[l] || c1 != c[l];
      if (std::fabs(std::sin(x[l])) > 1e-3) worst = std::max(worst, ulps(s1, std::sin(x[l])));
      if (std::fabs(std::cos(x[l])) > 1e-3) worst = std::max(worst, ulps(c1, std::cos(x[l])));
      EXPECT_NEAR(s1 * s1 + c1 * c1, 1.0, 5e-16);
    }
  }
  EXPECT_LE(worst, 2);
  EXPECT_EQ(differ, 0);
  double s, c;
  pmath::sincos_lanes(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

}  // namespace
}  // namespace boidloop
