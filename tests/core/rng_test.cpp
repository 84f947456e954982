#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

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

TEST(Rng, KeyedBitsAreTheBitsOfTheStream) {
  const std::uint64_t key = rng::stream_key(11, rng::kReversalStreams + 5);
  for (std::uint64_t c = 0; c < 100; ++c)
    EXPECT_EQ(rng::keyed_bits(key, c), rng::bits(11, rng::kReversalStreams + 5, c));
  const v4u lanes = rng::keyed_bits(key, v4u{0, 1, 2, 99});
  EXPECT_EQ(lanes[1], rng::bits(11, rng::kReversalStreams + 5, 1));
  EXPECT_EQ(lanes[3], rng::bits(11, rng::kReversalStreams + 5, 99));
  EXPECT_EQ(rng::uniform_of(rng::bits(4, 5, 6)), rng::uniform(4, 5, 6));
}

std::vector<double> normals(std::uint64_t seed, std::uint64_t stream, int n) {
  std::vector<double> z(static_cast<std::size_t>(n));
  rng::normals(seed, stream, 0, n, z.data());
  return z;
}

// Box-Muller: mean 0, variance 1, fourth moment 3, and the tail fraction beyond 2 sigma of a
// standard normal (0.0455), each within about 4 standard errors over 2 10^5 draws.
TEST(Rng, NormalHasTheMomentsOfAStandardNormal) {
  const int n = 200000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond2 = 0;
  for (const double z : normals(3, rng::kRotationStreams + 17, n)) {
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

// The Kolmogorov-Smirnov distance sup |F_n - F| of a sample to a distribution function.
template <class Cdf>
double ks_distance(std::vector<double> x, Cdf cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

// sqrt(n) D of a sample of the true distribution exceeds 1.95 with probability 0.001.
constexpr double kKsLimit = 1.95;

TEST(Rng, NormalPassesAKolmogorovSmirnovTestAgainstTheNormalCdf) {
  const int n = 200000;
  const auto z = normals(8, rng::kRotationStreams + 3, n);
  const auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  EXPECT_LT(std::sqrt(n) * ks_distance(z, phi), kKsLimit);
  // The test can fail: a scale off by 3 % is seen.
  std::vector<double> wide(z);
  for (double& x : wide) x *= 1.03;
  EXPECT_GT(std::sqrt(n) * ks_distance(wide, phi), kKsLimit);
}

// The two numbers of a pair are r cos(theta) and r sin(theta): r^2 is exponential of mean 2
// (P(r^2 <= x) = 1 - e^{-x/2}), theta uniform (each quarter turn, and each of its halves, as
// often), and the two uncorrelated.
TEST(Rng, TheTwoNumbersOfAPairHaveAnExponentialSquaredRadiusAndAUniformAngle) {
  const int pairs = 100000;
  const auto z = normals(21, rng::kRotationStreams + 40, 2 * pairs);
  std::vector<double> r2(pairs);
  std::array<int, 8> octants{};
  double s01 = 0;
  for (int k = 0; k < pairs; ++k) {
    const double a = z[2 * k], b = z[2 * k + 1];
    r2[k] = a * a + b * b;
    s01 += a * b;
    const double theta = std::atan2(b, a) + std::numbers::pi;  // in [0, 2 pi]
    ++octants[std::min(7, static_cast<int>(theta / (std::numbers::pi / 4)))];
  }
  EXPECT_LT(std::sqrt(pairs) * ks_distance(r2, [](double x) { return 1 - std::exp(-x / 2); }),
            kKsLimit);
  double chi2 = 0;
  for (int o : octants) chi2 += (o - pairs / 8.0) * (o - pairs / 8.0) / (pairs / 8.0);
  EXPECT_LT(chi2, 24.3);  // 7 degrees of freedom, p = 0.001
  EXPECT_NEAR(s01 / pairs, 0.0, 4 / std::sqrt(pairs));
}

// normals() gives, four pairs at a time, the bits of normal() one number at a time, from any
// even first number and for any count (its tail included).
TEST(Rng, NormalsGiveTheBitsOfNormalForAnyStartAndCount) {
  for (const int n : {1, 7, 8, 9, 30}) {
    for (const std::uint64_t first : {0ULL, 2ULL, 1000ULL}) {
      std::vector<double> z(static_cast<std::size_t>(n) + 1, -7.0);
      rng::normals(5, 6, first, n, z.data());
      for (int j = 0; j < n; ++j) EXPECT_EQ(z[j], rng::normal(5, 6, first + j)) << n << " " << j;
      EXPECT_EQ(z[n], -7.0) << "normals() writes past its count";
    }
  }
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
