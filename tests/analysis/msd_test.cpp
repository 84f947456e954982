#include "analysis/msd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"

namespace boidloop {
namespace {

struct Track {
  std::vector<double> x, y;
  double dt_sample = 0;
};

// A persistent random walk: speed v_p, heading diffusing with rate 1/tau_p (each step of h turns
// it by sqrt(2 h / tau_p) times a standard normal), sampled every tau_p / 10 for n_samples.
Track persistent_walk(double v_p, double tau_p, std::uint64_t seed, int n_samples) {
  const int sub = 20;  // steps per sample
  const double dt_sample = 0.1 * tau_p, h = dt_sample / sub;
  const double kick = std::sqrt(2 * h / tau_p);
  Track t;
  t.dt_sample = dt_sample;
  double x = 0, y = 0, theta = 0;
  std::uint64_t counter = 0;
  for (int k = 0; k < n_samples; ++k) {
    t.x.push_back(x), t.y.push_back(y);
    for (int s = 0; s < sub; ++s) {
      const double next = theta + kick * rng::normal(seed, 7, counter++);
      // The mean of the heading's cosine and sine over the step, to second order: the step's
      // displacement without the first-order bias of the heading at its start.
      x += v_p * h * 0.5 * (std::cos(theta) + std::cos(next));
      y += v_p * h * 0.5 * (std::sin(theta) + std::sin(next));
      theta = next;
    }
  }
  return t;
}

TEST(Msd, ThePersistentWalkIsBallisticThenDiffusive) {
  const double v = 0.7, tau = 3;
  // v^2 tau^2 (1 - tau / (3 tau_p) + ...) at small tau.
  EXPECT_NEAR(persistent_walk_msd(1e-4, v, tau), v * v * 1e-8 * (1 - 1e-4 / 9),
              1e-9 * v * v * 1e-8);
  const double long_lag = 1e4;
  EXPECT_NEAR(persistent_walk_msd(long_lag, v, tau), 4 * (0.5 * v * v * tau) * (long_lag - tau),
              1e-9 * long_lag);
}

TEST(Msd, OfAStraightLineIsTheSquareOfTheLag) {
  std::vector<double> x, y;
  for (int k = 0; k < 1001; ++k) x.push_back(0.3 * k), y.push_back(-0.4 * k);  // speed 0.5/sample
  const MsdCurve c = mean_squared_displacement(x, y, 2.0);
  ASSERT_FALSE(c.lag.empty());
  EXPECT_EQ(c.lag.front(), 2.0);
  EXPECT_EQ(c.lag.back(), 200.0);  // a tenth of the track's 1000 samples, times 2
  for (std::size_t k = 0; k < c.lag.size(); ++k)
    EXPECT_NEAR(c.msd[k], 0.0625 * c.lag[k] * c.lag[k], 1e-9 * c.msd[k]);
  // A straight line has no crossover to locate.
  const PersistenceFit f = fit_persistent_walk(c);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.reason.find("ballistic"), std::string::npos) << f.reason;
}

TEST(Msd, TheFitRecoversTheModelItselfExactly) {
  MsdCurve c;
  for (int k = 1; k <= 40; ++k) {
    c.lag.push_back(0.05 * std::pow(1.2, k));
    c.msd.push_back(persistent_walk_msd(c.lag.back(), 0.8, 1.7));
  }
  const PersistenceFit f = fit_persistent_walk(c);
  ASSERT_TRUE(f.ok) << f.reason;
  EXPECT_NEAR(f.tau_p, 1.7, 1e-6);
  EXPECT_NEAR(f.v_p, 0.8, 1e-6);
  EXPECT_NEAR(f.d_eff, 0.5 * 0.64 * 1.7, 1e-6);
}

// The acceptance test: a long synthetic walk, several persistence times, both numbers within 5%.
TEST(Msd, TheFitRecoversPersistenceTimeAndDiffusionOfASyntheticWalkWithinFivePercent) {
  const double v_p = 0.6;
  std::uint64_t seed = 1234;
  for (const double tau_p : {0.3, 2.0, 15.0}) {
    const Track t = persistent_walk(v_p, tau_p, seed++, 100000);  // 10^4 persistence times
    const PersistenceFit f = fit_persistent_walk(mean_squared_displacement(t.x, t.y, t.dt_sample));
    ASSERT_TRUE(f.ok) << f.reason;
    const double d_eff = 0.5 * v_p * v_p * tau_p;
    EXPECT_NEAR(f.tau_p / tau_p, 1.0, 0.05) << "tau_p " << tau_p << " fitted " << f.tau_p;
    EXPECT_NEAR(f.d_eff / d_eff, 1.0, 0.05) << "tau_p " << tau_p << " D_eff " << f.d_eff;
    EXPECT_NEAR(f.v_p / v_p, 1.0, 0.05) << "tau_p " << tau_p;
  }
}

TEST(Msd, TooFewSamplesGiveNoFit) {
  const std::vector<double> x{0, 1}, y{0, 0};
  EXPECT_TRUE(mean_squared_displacement(x, y, 1.0).lag.empty());
  const PersistenceFit f = fit_persistent_walk(mean_squared_displacement(x, y, 1.0));
  EXPECT_FALSE(f.ok);
  EXPECT_FALSE(f.reason.empty());
}

}  // namespace
}  // namespace boidloop
