#include "analysis/boundary_modes.hpp"
#include "analysis/norm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/observables.hpp"

namespace boidloop {

namespace {
// Half the angle from node i-1 to node i+1, normalised to sum to 1 (uniform if they cannot be).
std::vector<double> angle_weights(const std::vector<double>& theta) {
  const int n = static_cast<int>(theta.size());
  std::vector<double> w(theta.size());
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double next = theta[(i + 1) % n], prev = theta[(i + n - 1) % n];
    const double fwd = std::remainder(next - theta[i], 2 * std::numbers::pi);
    const double back = std::remainder(theta[i] - prev, 2 * std::numbers::pi);
    w[i] = 0.5 * (fwd + back);
    sum += w[i];
  }
  if (std::fabs(sum) < 1e-12) return std::vector<double>(theta.size(), 1.0 / n);
  for (double& v : w) v /= sum;
  return w;
}
}  // namespace

BoundaryModes boundary_modes(const State& s, int m_max, ModeAverage avg) {
  BoundaryModes modes;
  const int nn = s.n_nodes();
  m_max = std::max(m_max, 0);
  modes.amplitude.assign(static_cast<std::size_t>(m_max) + 1, 0.0);
  modes.phase.assign(static_cast<std::size_t>(m_max) + 1, 0.0);
  if (nn == 0) return modes;
  node_centroid(s, modes.cx, modes.cy);
  std::vector<double> r(static_cast<std::size_t>(nn)), theta(static_cast<std::size_t>(nn));
  for (int i = 0; i < nn; ++i) {
    const double dx = s.nx[i] - modes.cx, dy = s.ny[i] - modes.cy;
    r[i] = norm(dx, dy);
    theta[i] = std::atan2(dy, dx);
  }
  const std::vector<double> w =
      avg == ModeAverage::angle ? angle_weights(theta) : std::vector<double>(r.size(), 1.0 / nn);
  for (int i = 0; i < nn; ++i) modes.amplitude[0] += w[i] * r[i];
  // w_i r_i e^{i m theta_i} for m = 1, 2, ... by repeated multiplication with e^{i theta_i}
  // = (dx + i dy)/r: no trigonometric call inside the loop over modes.
  std::vector<double> zr(r.size()), zi(r.size()), pr(r.size()), pi(r.size());
  for (int i = 0; i < nn; ++i) {
    const double dx = s.nx[i] - modes.cx, dy = s.ny[i] - modes.cy;
    zr[i] = r[i] > 0 ? dx / r[i] : 1.0;
    zi[i] = r[i] > 0 ? dy / r[i] : 0.0;
    pr[i] = w[i] * r[i], pi[i] = 0.0;
  }
  for (int m = 1; m <= m_max; ++m) {
    double re = 0, im = 0;
    for (int i = 0; i < nn; ++i) {
      const double a = pr[i] * zr[i] - pi[i] * zi[i];
      pi[i] = pr[i] * zi[i] + pi[i] * zr[i];
      pr[i] = a;
      re += pr[i];
      im += pi[i];
    }
    modes.amplitude[m] = 2 * norm(re, im);
    modes.phase[m] = -std::atan2(im, re);
  }
  return modes;
}

double band_sum(const BoundaryModes& modes, int m_lo, int m_hi) {
  double sum = 0;
  for (int m = std::max(m_lo, 0); m <= std::min(m_hi, modes.m_max()); ++m)
    sum += modes.amplitude[m];
  return sum;
}

DominantMode dominant_mode(const BoundaryModes& modes, int m_min) {
  DominantMode d;
  for (int m = std::max(m_min, 1); m <= modes.m_max(); ++m)
    if (modes.amplitude[m] > d.amplitude) d.m = m, d.amplitude = modes.amplitude[m];
  const double a0 = modes.m_max() >= 0 ? modes.amplitude[0] : 0.0;
  d.relative = a0 > 0 ? d.amplitude / a0 : 0.0;
  return d;
}

}  // namespace boidloop
