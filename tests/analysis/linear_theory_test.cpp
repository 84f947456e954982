#include "analysis/linear_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/model.hpp"

namespace boidloop {
namespace {

TEST(LinearTheory, CriticalWavelengthAtTheDefaults) {
  const Params p;                              // alpha_bend = 1e-3, mass ratio 10
  EXPECT_NEAR(theory::k_crit(p), 37.8, 0.05);  // Eq. (25)
  EXPECT_NEAR(2 * std::numbers::pi / theory::k_crit(p), 0.166, 0.001);       // docs/model.md
  EXPECT_NEAR(theory::lambda_crit_eq27(p), 0.16, 1e-12);                     // Eq. (27)
  EXPECT_NEAR(2 * std::numbers::pi / theory::k_crit_approx(p), 0.16, 0.01);  // Eq. (26)
}

TEST(LinearTheory, PhaseVelocityIsV0AtKCrit) {
  for (double beta : {0.0, 0.8}) {
    const Params p;
    EXPECT_NEAR(theory::phase_velocity(p, theory::k_crit(p, beta), beta), 1.0, 1e-12);
  }
}

TEST(LinearTheory, Eq24WithoutSwimPressureIsEq22) {
  const Params p;
  const double mu = line_density(p), T = tension(p);
  for (double k : {1.0, 10.0, 40.0}) {
    const double eq22 = p.alpha_bend / mu * std::pow(k, 4) + T / mu * k * k;
    EXPECT_NEAR(theory::omega2(p, k, 0.0), eq22, 1e-12 * eq22);
  }
}

TEST(LinearTheory, GrowthRateAtKCritMatchesTheClosedFormOfEq31) {
  const Params p;
  const double delta = 0.1, k = theory::k_crit(p);
  const double g = theory::growth_rate(p, k, delta);
  // First form of Eq. (31): at k_crit, Re omega = k v0 exactly.
  EXPECT_NEAR(g, tension(p) * delta / (2 * line_density(p)) * k, 1e-14);
  // The numerical form uses k_crit of Eq. (26) instead of Eq. (25); the ratio is all that differs.
  EXPECT_NEAR(g / theory::growth_rate_eq31(p, delta), k / theory::k_crit_approx(p), 0.003);
  EXPECT_NEAR(theory::growth_rate_eq31(p, delta), 0.2, 1e-12);
  EXPECT_NEAR(theory::delta_lag_from_growth(p, 0.2), 0.1, 1e-12);
}

}  // namespace
}  // namespace boidloop
