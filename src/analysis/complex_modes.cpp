#include "analysis/complex_modes.hpp"

#include <cmath>

#include "analysis/boundary_modes.hpp"
#include "analysis/norm.hpp"
#include "analysis/observables.hpp"

namespace boidloop {

std::vector<double> node_angles(const State& s, double cx, double cy) {
  std::vector<double> theta(static_cast<std::size_t>(s.n_nodes()));
  for (int i = 0; i < s.n_nodes(); ++i) theta[i] = std::atan2(s.ny[i] - cy, s.nx[i] - cx);
  return theta;
}

ModeVector field_modes(std::span<const double> theta, std::span<const double> f, int m_max) {
  ModeVector modes(static_cast<std::size_t>(m_max < 0 ? 0 : m_max) + 1);
  if (theta.empty()) return modes;
  const std::vector<double> w = angle_weights({theta.begin(), theta.end()});
  // e^{-i m theta_i} by repeated multiplication: one trigonometric call per node, not per mode.
  std::vector<std::complex<double>> step(theta.size()), term(theta.size());
  for (std::size_t i = 0; i < theta.size(); ++i) {
    step[i] = std::polar(1.0, -theta[i]);
    term[i] = w[i] * f[i];
    modes[0] += term[i];
  }
  for (std::size_t m = 1; m < modes.size(); ++m) {
    std::complex<double> sum = 0;
    for (std::size_t i = 0; i < theta.size(); ++i) sum += (term[i] *= step[i]);
    modes[m] = 2.0 * sum;
  }
  return modes;
}

ModeVector displacement_modes(const State& s, int m_max) {
  double cx = 0, cy = 0;
  if (s.n_nodes() > 0) node_centroid(s, cx, cy);
  const std::vector<double> theta = node_angles(s, cx, cy);
  std::vector<double> r(theta.size());
  for (int i = 0; i < s.n_nodes(); ++i) r[i] = norm(s.nx[i] - cx, s.ny[i] - cy);
  return field_modes(theta, r, m_max);
}

ModeVector pressure_modes(const Model& model, const State& s, int m_max) {
  double cx = 0, cy = 0;
  if (s.n_nodes() > 0) node_centroid(s, cx, cy);
  const SwimPressure p = swim_pressure(model, s);
  if (p.profile.empty()) return ModeVector(static_cast<std::size_t>(m_max < 0 ? 0 : m_max) + 1);
  return field_modes(node_angles(s, cx, cy), p.profile, m_max);
}

double loop_rotation(const State& s) {
  if (s.n_nodes() == 0) return 0;
  double cx = 0, cy = 0;
  node_centroid(s, cx, cy);
  double sum = 0;
  for (int i = 0; i < s.n_nodes(); ++i) {
    const double dx = s.nx[i] - cx, dy = s.ny[i] - cy, r2 = dx * dx + dy * dy;
    if (r2 > 0) sum += (dx * s.uy[i] - dy * s.ux[i]) / r2;
  }
  return sum / s.n_nodes();
}

}  // namespace boidloop
