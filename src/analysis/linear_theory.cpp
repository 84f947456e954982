#include "analysis/linear_theory.hpp"

#include <cmath>
#include <numbers>

#include "core/model.hpp"

namespace boidloop::theory {

double omega2(const Params& p, double k, double beta_swim) {
  const double mu = line_density(p), T = tension(p);
  return p.alpha_bend / mu * k * k * k * k + T * (1 - beta_swim) / mu * k * k;
}

double phase_velocity(const Params& p, double k, double beta_swim) {
  return std::sqrt(omega2(p, k, beta_swim)) / k;
}

double k_crit(const Params& p, double beta_swim) {
  const double mu = line_density(p), T = tension(p);
  const double num = mu - T * (1 - beta_swim);  // mu v0^2 - T (1 - beta), v0 = 1
  return num >= 0 ? std::sqrt(num / p.alpha_bend) : std::nan("");
}

double k_crit_approx(const Params& p) {
  return std::sqrt(1.0 / (2 * std::numbers::pi * p.alpha_bend)) * std::sqrt(p.mass_ratio);
}

double lambda_crit_eq27(const Params& p) {
  return 0.16 * std::sqrt(p.alpha_bend / 1e-3) * std::sqrt(10.0 / p.mass_ratio);
}

double growth_rate(const Params& p, double k, double delta_lag, double beta_swim) {
  const double mu = line_density(p), T = tension(p);
  return delta_lag * T * k * k / (2 * mu * std::sqrt(omega2(p, k, beta_swim)));
}

double growth_rate_eq31(const Params& p, double delta_lag) {
  return 2 * delta_lag * std::sqrt(1e-3 / p.alpha_bend) * std::sqrt(10.0 / p.mass_ratio);
}

double delta_lag_from_growth(const Params& p, double gamma) {
  return gamma / growth_rate_eq31(p, 1.0);
}

}  // namespace boidloop::theory
