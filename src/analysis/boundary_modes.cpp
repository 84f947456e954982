#include "analysis/boundary_modes.hpp"
#include "analysis/norm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/observables.hpp"
#include "core/simd.hpp"

namespace boidloop {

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

BoundaryModes boundary_modes(const State& s, int m_max, ModeAverage avg) {
  BoundaryModes modes;
  const int nn = s.n_nodes();
  m_max = std::max(m_max, 0);
  modes.amplitude.assign(static_cast<std::size_t>(m_max) + 1, 0.0);
  modes.phase.assign(static_cast<std::size_t>(m_max) + 1, 0.0);
  if (nn == 0) return modes;
  node_centroid(s, modes.cx, modes.cy);
  // Node i as w_i r_i e^{i theta_i}, with e^{i theta_i} = (dx + i dy)/r, in blocks of four
  // lanes (the padding has weight 0), so that the sums over nodes run four at a time.
  const int blocks = (nn + 3) / 4;
  std::vector<v4d> zr(blocks), zi(blocks), pr(blocks), pi(blocks);
  std::vector<double> r(static_cast<std::size_t>(nn)), theta;
  for (int i = 0; i < nn; ++i) r[i] = norm(s.nx[i] - modes.cx, s.ny[i] - modes.cy);
  if (avg == ModeAverage::angle) {
    theta.resize(r.size());
    for (int i = 0; i < nn; ++i) theta[i] = std::atan2(s.ny[i] - modes.cy, s.nx[i] - modes.cx);
  }
  const std::vector<double> w =
      avg == ModeAverage::angle ? angle_weights(theta) : std::vector<double>(r.size(), 1.0 / nn);
  for (int i = 0; i < nn; ++i) {
    const double dx = s.nx[i] - modes.cx, dy = s.ny[i] - modes.cy;
    modes.amplitude[0] += w[i] * r[i];
    zr[i / 4][i % 4] = r[i] > 0 ? dx / r[i] : 1.0;
    zi[i / 4][i % 4] = r[i] > 0 ? dy / r[i] : 0.0;
    pr[i / 4][i % 4] = w[i] * r[i];
  }
  // m = 1, 2, ... by repeated multiplication with e^{i theta_i}: no trigonometric call here.
  for (int m = 1; m <= m_max; ++m) {
    v4d re = {}, im = {};
    for (int k = 0; k < blocks; ++k) {
      const v4d a = pr[k] * zr[k] - pi[k] * zi[k];
      pi[k] = pr[k] * zi[k] + pi[k] * zr[k];
      pr[k] = a;
      re += pr[k];
      im += pi[k];
    }
    const double sum_re = (re[0] + re[1]) + (re[2] + re[3]);
    const double sum_im = (im[0] + im[1]) + (im[2] + im[3]);
    modes.amplitude[m] = 2 * norm(sum_re, sum_im);
    modes.phase[m] = -std::atan2(sum_im, sum_re);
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
