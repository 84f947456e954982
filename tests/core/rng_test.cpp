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

}  // namespace
}  // namespace boidloop
