#include "analysis/growth_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

struct Series {
  std::vector<double> t, y;
};

// Samples of f(t) plus Gaussian noise of size sigma, t = 0, dt, ..., t_max.
template <class F>
Series sampled(F f, double sigma, std::uint64_t seed, double t_max = 50, double dt = 0.05) {
  Series s;
  for (int k = 0; k * dt <= t_max + 1e-9; ++k) {
    s.t.push_back(k * dt);
    s.y.push_back(f(k * dt) + sigma * testing::gaussian(seed, 7, k));
  }
  return s;
}

// ln of a logistic amplitude: growth e^{gamma t} from a0 that saturates at a_sat.
auto logistic(double gamma, double a0, double a_sat) {
  return [=](double t) {
    const double e = std::exp(gamma * t);
    return std::log(a0 * e / (1 + a0 * (e - 1) / a_sat));
  };
}

TEST(GrowthFit, RecoversTheRateOfALogistic) {
  const double gamma = 0.2;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Series s = sampled(logistic(gamma, 1e-4, 0.1), 0.05, seed);
    const GrowthFit g = fit_growth(s.t, s.y);
    ASSERT_TRUE(g.growth) << g.reason;
    EXPECT_TRUE(g.reason.empty());
    EXPECT_NEAR(g.gamma, gamma, 0.05 * gamma) << "seed " << seed;
    EXPECT_GT(g.gamma_err, 0.0);
    EXPECT_LT(g.gamma_err, 0.01 * gamma);
    EXPECT_LT(g.t_start, 10.0);  // the growth starts at once and bends from t ~ 25 on
    EXPECT_GT(g.t_end, 15.0);
    EXPECT_LT(g.t_end, 35.0);
    EXPECT_NEAR(g.rise, g.gamma * (g.t_end - g.t_start), 1e-12);
    EXPECT_GE(g.r2, 0.9);
    EXPECT_GT(g.n_points, 100);
  }
}

TEST(GrowthFit, FindsGrowthAfterADecay) {
  // A decaying transient hides the growing mode until t ~ 20.
  const auto f = [](double t) {
    return std::log(0.05 * std::exp(-0.3 * t) + 2e-6 * std::exp(0.25 * t));
  };
  const GrowthFit g = fit_growth(sampled(f, 0.03, 11).t, sampled(f, 0.03, 11).y);
  ASSERT_TRUE(g.growth) << g.reason;
  EXPECT_NEAR(g.gamma, 0.25, 0.05 * 0.25);
  EXPECT_GT(g.t_start, 20.0);
}

TEST(GrowthFit, ExactLine) {
  const Series s = sampled([](double t) { return -6 + 0.2 * t; }, 0.0, 1, 20, 0.1);
  const GrowthFit g = fit_growth(s.t, s.y);
  ASSERT_TRUE(g.growth) << g.reason;
  EXPECT_NEAR(g.gamma, 0.2, 1e-9);
  EXPECT_LT(g.gamma_err, 1e-6);
}

TEST(GrowthFit, FlatNoiseIsNoGrowth) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Series s = sampled([](double) { return -4.0; }, 0.1, seed);
    const GrowthFit g = fit_growth(s.t, s.y);
    EXPECT_FALSE(g.growth) << "seed " << seed << ": gamma " << g.gamma;
    EXPECT_FALSE(g.reason.empty());
  }
}

TEST(GrowthFit, DecayIsNoGrowth) {
  const Series s = sampled([](double t) { return -2 - 0.2 * t; }, 0.05, 3);
  const GrowthFit g = fit_growth(s.t, s.y);
  EXPECT_FALSE(g.growth);
  EXPECT_NE(g.reason.find("rises steadily"), std::string::npos) << g.reason;
}

TEST(GrowthFit, SlowDriftBelowOneEFoldIsNoGrowth) {
  const Series s = sampled([](double t) { return -4 + 0.01 * t; }, 0.01, 4);  // 0.5 e-folds
  EXPECT_FALSE(fit_growth(s.t, s.y).growth);
}

TEST(GrowthFit, LongSeriesAreBlockAveraged) {
  const Series s = sampled(logistic(0.2, 1e-4, 0.1), 0.05, 5, 50, 0.0025);  // 20001 samples
  const GrowthFit g = fit_growth(s.t, s.y);
  ASSERT_TRUE(g.growth) << g.reason;
  EXPECT_NEAR(g.gamma, 0.2, 0.05 * 0.2);
}

TEST(GrowthFit, BadInputHasAReason) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7}, y = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_NE(fit_growth(t, std::vector<double>(3, 0.0)).reason.find("length"), std::string::npos);
  std::vector<double> bad = y;
  bad[4] = -std::numeric_limits<double>::infinity();  // ln of a zero band sum
  EXPECT_NE(fit_growth(t, bad).reason.find("non-finite"), std::string::npos);
  std::vector<double> back = t;
  back[3] = 1;
  EXPECT_NE(fit_growth(back, y).reason.find("increase"), std::string::npos);
  EXPECT_NE(fit_growth(std::vector<double>{0, 1}, std::vector<double>{0, 1}).reason.find("shorter"),
            std::string::npos);
  EXPECT_FALSE(fit_growth(t, bad).growth);
}

}  // namespace
}  // namespace boidloop
