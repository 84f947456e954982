#include "analysis/msd.hpp"

#include <algorithm>
#include <cmath>

namespace boidloop {

namespace {

// The distinct whole lags (in samples) about evenly spaced in log from 1 to max_lag.
std::vector<int> log_spaced_lags(int max_lag) {
  std::vector<int> lags;
  for (int k = 0; k < kMsdLags; ++k) {
    const double f = kMsdLags == 1 ? 0.0 : static_cast<double>(k) / (kMsdLags - 1);
    const int lag = static_cast<int>(std::lround(std::pow(static_cast<double>(max_lag), f)));
    if (lags.empty() || lag > lags.back()) lags.push_back(lag);
  }
  return lags;
}

// The persistent walk's shape at fixed tau_p: MSD = v_p^2 g(tau).
double shape(double tau, double tau_p) {
  const double x = tau / tau_p;
  // x - 1 + e^{-x} loses every digit to cancellation at small x: its series there.
  const double h = x < 1e-3 ? x * x * (0.5 - x / 6.0 + x * x / 24.0) : x - 1 + std::exp(-x);
  return 2 * tau_p * tau_p * h;
}

struct Trial {
  double tau_p = 0, v2 = 0, cost = 0;
};

// The lags, their MSD and the weight of each relative residual.
struct Points {
  std::vector<double> lag, msd, weight;
};

// The best v_p^2 at this tau_p and the weighted sum of squared relative residuals it leaves:
// minimise sum w_k (v2 q_k - 1)^2 with q_k = g_k / msd_k, so v2 = sum w q / sum w q^2.
Trial trial(const Points& p, double tau_p) {
  double swq = 0, swqq = 0;
  for (std::size_t k = 0; k < p.lag.size(); ++k) {
    const double q = shape(p.lag[k], tau_p) / p.msd[k];
    swq += p.weight[k] * q, swqq += p.weight[k] * q * q;
  }
  Trial t{tau_p, swqq > 0 ? swq / swqq : 0.0, 0.0};
  for (std::size_t k = 0; k < p.lag.size(); ++k) {
    const double r = t.v2 * shape(p.lag[k], tau_p) / p.msd[k] - 1;
    t.cost += p.weight[k] * r * r;
  }
  return t;
}

}  // namespace

MsdCurve mean_squared_displacement(std::span<const double> x, std::span<const double> y,
                                   double dt_sample) {
  MsdCurve c;
  c.dt_sample = dt_sample;
  const int n = static_cast<int>(std::min(x.size(), y.size()));
  if (n < 3) return c;
  const int max_lag = std::max(1, static_cast<int>(kMsdMaxLagFraction * (n - 1)));
  for (const int lag : log_spaced_lags(max_lag)) {
    double sum = 0;
    for (int k = 0; k + lag < n; ++k) {
      const double dx = x[k + lag] - x[k], dy = y[k + lag] - y[k];
      sum += dx * dx + dy * dy;
    }
    c.lag.push_back(lag * dt_sample);
    c.msd.push_back(sum / (n - lag));
    c.pairs.push_back(n - lag);
  }
  return c;
}

double persistent_walk_msd(double tau, double v_p, double tau_p) {
  return v_p * v_p * shape(tau, tau_p);
}

PersistenceFit fit_persistent_walk(const MsdCurve& c) {
  PersistenceFit f;
  // Each relative residual weighs as the stretches of its lag that do not overlap, pairs / lag
  // in samples: the relative variance of an MSD grows in proportion to the lag where the walk is
  // diffusive, and the long lags would otherwise pull the fit about with their noise.
  Points pts;
  for (std::size_t k = 0; k < c.lag.size(); ++k) {
    if (!(c.msd[k] > 0 && std::isfinite(c.msd[k]) && c.lag[k] > 0)) continue;
    const double samples = c.dt_sample > 0 ? c.lag[k] / c.dt_sample : 1.0;
    const double pairs = k < c.pairs.size() ? c.pairs[k] : 1.0;
    pts.lag.push_back(c.lag[k]), pts.msd.push_back(c.msd[k]);
    pts.weight.push_back(pairs / std::max(samples, 1.0));
  }
  const std::vector<double>& lag = pts.lag;
  f.n_lags = static_cast<int>(lag.size());
  if (f.n_lags < 5) {
    f.reason = std::to_string(f.n_lags) + " lags with a positive MSD, fewer than 5";
    return f;
  }
  f.lag_min = lag.front(), f.lag_max = lag.back();
  // The scan: 20 points a decade over log tau_p in [lag_min / 1e4, lag_max * 1e4].
  const double lo = std::log(f.lag_min * 1e-4), hi = std::log(f.lag_max * 1e4);
  const int n_scan = static_cast<int>(20 * (hi - lo) / std::log(10.0)) + 1;
  const double step = (hi - lo) / (n_scan - 1);
  int best = 0;
  Trial best_trial = trial(pts, std::exp(lo));
  for (int k = 1; k < n_scan; ++k) {
    const Trial t = trial(pts, std::exp(lo + k * step));
    if (t.cost < best_trial.cost) best_trial = t, best = k;
  }
  if (best == 0 || best == n_scan - 1) {
    f.reason = best == 0 ? "diffusive at every lag: tau_p below the shortest lag"
                         : "ballistic at every lag: tau_p beyond the longest lag";
    return f;
  }
  // Golden sections on log tau_p in the scan interval about the best point.
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double a = lo + (best - 1) * step, b = lo + (best + 1) * step;
  for (int it = 0; it < 60; ++it) {
    const double u = b - g * (b - a), v = a + g * (b - a);
    if (trial(pts, std::exp(u)).cost < trial(pts, std::exp(v)).cost)
      b = v;
    else
      a = u;
  }
  const Trial t = trial(pts, std::exp(0.5 * (a + b)));
  f.ok = true;
  f.tau_p = t.tau_p;
  f.v_p = std::sqrt(t.v2);
  f.d_eff = 0.5 * t.v2 * t.tau_p;
  double total_weight = 0;
  for (const double w : pts.weight) total_weight += w;
  f.rms_relative_residual = std::sqrt(t.cost / total_weight);
  return f;
}

}  // namespace boidloop
