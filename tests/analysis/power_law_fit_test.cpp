// The power-law fit through brackets: exact laws come back exactly, the interval of the exponent
// against a hand computation, scatter beyond the brackets widening it, and Student's t.

#include "analysis/power_law_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace boidloop {
namespace {

TEST(PowerLawFit, StudentQuantilesOfTheTable) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(5), 2.571);
  EXPECT_DOUBLE_EQ(student_t_975(30), 2.042);
  EXPECT_NEAR(student_t_975(40), 2.0211, 1e-4);   // tables: 2.021
  EXPECT_NEAR(student_t_975(120), 1.9799, 1e-4);  // tables: 1.980
  EXPECT_TRUE(std::isnan(student_t_975(0)));
}

TEST(PowerLawFit, BracketsAroundAnExactLawGiveItsExponent) {
  // y = 0.8 x^-1/2, each value bracketed by a factor 1.25 centred in log.
  std::vector<double> x, lo, hi;
  for (double n = 50; n <= 3200; n *= 2) {
    const double y = 0.8 / std::sqrt(n);
    x.push_back(n), lo.push_back(y / std::sqrt(1.25)), hi.push_back(y * std::sqrt(1.25));
  }
  const PowerLawFit f = fit_power_law(x, lo, hi);
  ASSERT_TRUE(f.ok) << f.reason;
  EXPECT_EQ(f.n, 7);
  EXPECT_NEAR(f.exponent, -0.5, 1e-12);
  EXPECT_NEAR(f.prefactor, 0.8, 1e-12);
  EXPECT_NEAR(f.chi2, 0, 1e-20);
  // Equal weights: se(b) = s / sqrt(sum (u - mean u)^2), s = ln 1.25 / sqrt 12, u = ln 50 + k ln 2.
  const double s = std::log(1.25) / std::sqrt(12.0);
  double suu = 0;
  for (int k = 0; k < 7; ++k) suu += (k - 3.0) * (k - 3.0) * std::log(2.0) * std::log(2.0);
  EXPECT_NEAR(f.exponent_err, s / std::sqrt(suu), 1e-12);
  EXPECT_NEAR(f.exponent_hi - f.exponent, 2.571 * f.exponent_err, 1e-12);
  EXPECT_LT(f.exponent_lo, -0.5);
  EXPECT_GT(f.exponent_hi, -0.5);
}

TEST(PowerLawFit, ScatterBeyondTheBracketsWidensTheInterval) {
  // Narrow brackets about a line with large scatter: the interval follows the scatter.
  const std::vector<double> x{1, 2, 4, 8, 16};
  const std::vector<double> y{1.0, 0.5, 0.9, 0.2, 0.3};
  std::vector<double> lo, hi;
  for (double v : y) lo.push_back(v / 1.01), hi.push_back(v * 1.01);
  const PowerLawFit f = fit_power_law(x, lo, hi);
  ASSERT_TRUE(f.ok);
  EXPECT_GT(f.chi2 / 3, 1);
  // Unweighted least squares on (ln x, ln y): the same slope, and its usual standard error.
  double mu = 0, mv = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mu += std::log(x[i]) / 5, mv += std::log(y[i]) / 5;
  double suu = 0, suv = 0, ssr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    suu += (std::log(x[i]) - mu) * (std::log(x[i]) - mu);
    suv += (std::log(x[i]) - mu) * (std::log(y[i]) - mv);
  }
  const double b = suv / suu;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = std::log(y[i]) - mv - b * (std::log(x[i]) - mu);
    ssr += r * r;
  }
  EXPECT_NEAR(f.exponent, b, 1e-12);
  EXPECT_NEAR(f.exponent_err, std::sqrt(ssr / 3 / suu), 1e-12);
}

TEST(PowerLawFit, TooFewOrBadPointsAreNoFit) {
  EXPECT_FALSE(
      fit_power_law(std::vector<double>{1, 2}, std::vector<double>{1, 1}, std::vector<double>{2, 2})
          .ok);
  const PowerLawFit bad = fit_power_law(std::vector<double>{1, 2, 0}, std::vector<double>{1, 1, 1},
                                        std::vector<double>{2, 2, 2});
  EXPECT_FALSE(bad.ok);
  EXPECT_FALSE(bad.reason.empty());
  EXPECT_FALSE(fit_power_law(std::vector<double>{2, 2, 2}, std::vector<double>{1, 1, 1},
                             std::vector<double>{2, 2, 2})
                   .ok);
}

}  // namespace
}  // namespace boidloop
