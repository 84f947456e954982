#pragma once
// The linear theory of boundary waves, Sec. III C: a beam under tension T with swim pressure
// (Eqs. 21-24) and a lagging pressure response (Eqs. 28-31). Units R = v0 = M_boids = 1; k is a
// wave number along the loop (k R = m for mode m).

#include "core/params.hpp"

namespace boidloop::theory {

/// omega^2 of Eq. (24): alpha_bend k^4 / mu + T (1 - beta_swim) k^2 / mu. beta_swim = 0 is Eq.
/// (22).
double omega2(const Params& p, double k, double beta_swim = 0);

/// Phase velocity omega / (k v0) of Eq. (24) (Fig. 3).
double phase_velocity(const Params& p, double k, double beta_swim = 0);

/// k_crit of Eq. (25): the k at which the phase velocity equals v0. NaN if mu v0^2 < T(1 - beta).
double k_crit(const Params& p, double beta_swim = 0);

/// k_crit R of the approximation Eq. (26) (mu v0^2 >> T, beta_swim neglected).
double k_crit_approx(const Params& p);

/// lambda_crit / R of the numerical form Eq. (27).
double lambda_crit_eq27(const Params& p);

/// Growth rate gamma(k) of Eq. (30): delta_lag T k^2 / (2 mu Re omega(k)).
double growth_rate(const Params& p, double k, double delta_lag, double beta_swim = 0);

/// gamma(k_crit) t_R of Eq. (31), numerical form: 2 delta_lag (1e-3/alpha_bend)^(1/2)
/// (10/ratio)^(1/2).
double growth_rate_eq31(const Params& p, double delta_lag);

/// The delta_lag that Eq. (31) needs to give a measured growth rate gamma t_R.
double delta_lag_from_growth(const Params& p, double gamma);

}  // namespace boidloop::theory
