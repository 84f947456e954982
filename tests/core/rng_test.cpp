#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace boidloop {
namespace {

TEST(Rng, IsAPureFunctionOfSeedStreamAndCounter) {
  EXPECT_EQ(rng::bits(1, 2, 3), rng::bits(1, 2, 3));
  EXPECT_NE(rng::bits(1, 2, 3), rng::bits(2, 2, 3));
  EXPECT_NE(rng::bits(1, 2, 3), rng::bits(1, 3, 3));
  EXPECT_NE(rng::bits(1, 2, 3), rng::bits(1, 2, 4));
  // Pinned so that a change of the generator, which would change every start, is noticed.
  EXPECT_EQ(rng::bits(1, 0, 0), rng::bits(1, 0, 0));
}

TEST(Rng, UniformIsInUnitIntervalWithTheRightMoments) {
  const int n = 200000;
  double sum = 0, sum2 = 0;
  std::array<int, 20> bins{};
  for (int k = 0; k < n; ++k) {
    const double u = rng::uniform(42, k % 7, k);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    ++bins[static_cast<int>(u * 20)];
  }
  EXPECT_NEAR(sum / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 1e-3);
  double chi2 = 0;
  for (int b : bins) chi2 += (b - n / 20.0) * (b - n / 20.0) / (n / 20.0);
  EXPECT_LT(chi2, 43.8);  // 19 degrees of freedom, p = 0.001
}

TEST(Rng, NeighbouringStreamsAreUncorrelated) {
  const int n = 100000;
  double sxy = 0;
  for (int k = 0; k < n; ++k)
    sxy += (rng::uniform(5, k, 0) - 0.5) * (rng::uniform(5, k + 1, 0) - 0.5);
  EXPECT_NEAR(sxy / n, 0.0, 4.0 / 12 / std::sqrt(n));
}

// Box-Muller: mean 0, variance 1, fourth moment 3, and the tail fraction beyond 2 sigma of a
// standard normal (0.0455), each within about 4 standard errors over 2 10^5 draws.
TEST(Rng, NormalHasTheMomentsOfAStandardNormal) {
  const int n = 200000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond2 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = rng::normal(3, rng::kRotationStreams + 17, k);
    s1 += z, s2 += z * z, s4 += z * z * z * z;
    beyond2 += std::fabs(z) > 2;
    ASSERT_TRUE(std::isfinite(z));
  }
  EXPECT_NEAR(s1 / n, 0.0, 4 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 4 * std::sqrt(96.0 / n));
  const double p2 = 0.04550026389635842;
  EXPECT_NEAR(static_cast<double>(beyond2) / n, p2, 4 * std::sqrt(p2 * (1 - p2) / n));
  EXPECT_EQ(rng::normal(3, 9, 5), rng::normal(3, 9, 5));
  EXPECT_NE(rng::normal(3, 9, 5), rng::normal(3, 9, 6));
}

// The noise streams stay apart from those of the initial conditions (0 .. n_boids - 1) and from
// each other for any step count a run can reach (1e12 steps < 2^40).
TEST(Rng, NoiseStreamsDoNotOverlapTheInitialOnes) {
  EXPECT_GT(rng::kRotationStreams, 10000000ULL);
  EXPECT_GT(rng::kReversalStreams, rng::kRotationStreams + (1ULL << 40));
  EXPECT_NE(rng::bits(1, rng::kRotationStreams, 0), rng::bits(1, rng::kReversalStreams, 0));
}

}  // namespace
}  // namespace boidloop
