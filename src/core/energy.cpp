#include "core/energy.hpp"

#include <cmath>

#include "core/portable_math.hpp"
#include "core/self_repel_forces.hpp"

namespace boidloop {

namespace {
// The square root of the sum of squares: IEEE-exact operations only, as everywhere in core/ (the
// platform's std::hypot may differ in its last bit from one library to another).
double distance(double dx, double dy) {
  return std::sqrt(dx * dx + dy * dy);
}
}  // namespace

double repel_energy(const Model& m, const State& s) {
  const double cut = m.cut_repel();
  double e = 0;
  for (int i = 0; i < s.n_boids(); ++i)
    for (int j = i + 1; j < s.n_boids(); ++j) {
      const double r = distance(s.x[i] - s.x[j], s.y[i] - s.y[j]);
      if (r > 0 && r < cut) e += m.m_boid * m.u_repel * pmath::exp(-r / m.d_repel);
    }
  return e;
}

double spring_energy(const Model& m, const State& s) {
  const int n = s.n_nodes();
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + n - 1) % n;
    const double r = distance(s.nx[i] - s.nx[j], s.ny[i] - s.ny[j]);
    const double k = m.profiled() ? m.k_s_spring[j] : m.k_s;  // spring j -> j+1 = i
    e += 0.5 * k * (r - m.delta_s) * (r - m.delta_s);
  }
  return e;
}

double bend_energy(const Model& m, const State& s) {
  const int n = s.n_nodes();
  if (m.profiled()) {  // sum_i alpha_i |D_i|^2 / (2 Ds^3)
    double e = 0;
    for (int i = 0; i < n; ++i) {
      const int im1 = (i + n - 1) % n, ip1 = (i + 1) % n;
      const double dx = s.nx[im1] - 2.0 * s.nx[i] + s.nx[ip1];
      const double dy = s.ny[im1] - 2.0 * s.ny[i] + s.ny[ip1];
      e += m.alpha_node[i] * (dx * dx + dy * dy);
    }
    return 0.5 * e / (m.delta_s * m.delta_s * m.delta_s);
  }
  const double c = m.alpha_bend / (m.delta_s * m.delta_s * m.delta_s);
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n, i2 = (i + 2) % n;
    const double xi = s.nx[i], yi = s.ny[i];
    e += c * (3.0 * (xi * xi + yi * yi) + (xi * s.nx[i2] + yi * s.ny[i2]) -
              4.0 * (xi * s.nx[i1] + yi * s.ny[i1]));
  }
  return e;
}

double interact_energy(const Model& m, const State& s) {
  const double cut = m.cut_interact();
  double e = 0;
  for (int i = 0; i < s.n_boids(); ++i)
    for (int j = 0; j < s.n_nodes(); ++j) {
      const double r = distance(s.x[i] - s.nx[j], s.y[i] - s.ny[j]);
      if (r > 0 && r < cut) e += m.f_interact * m.d_interact * pmath::exp(-r / m.d_interact);
    }
  return e;
}

double kinetic_energy(const Model& m, const State& s) {
  double eb = 0, en = 0;
  for (int i = 0; i < s.n_boids(); ++i) eb += s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
  for (int i = 0; i < s.n_nodes(); ++i)
    en += (m.profiled() ? m.m_nodes[i] : 1.0) * (s.ux[i] * s.ux[i] + s.uy[i] * s.uy[i]);
  return 0.5 * (m.m_boid * eb + (m.profiled() ? en : m.m_node * en));
}

double self_repel_energy(const Model& m, const State& s) {
  if (!m.self_repulsion()) return 0;
  const double cut = m.cut_self_repel(), d = m.d_self_repel;
  const int n = s.n_nodes();
  double e = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (loop_separation(i, j, n) < kSelfRepelMinSeparation) continue;
      const double r = distance(s.nx[i] - s.nx[j], s.ny[i] - s.ny[j]);
      if (r > 0 && r < cut) e += m.f_self_repel * d * pmath::exp(-r / d);
    }
  return e;
}

}  // namespace boidloop
