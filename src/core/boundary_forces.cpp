#include "core/boundary_forces.hpp"
#include "core/force_laws.hpp"
#include "core/parallel.hpp"

namespace boidloop {

namespace {

// The same forces along a loop that varies (Model::profiled): the bending force with alpha_i by
// node is minus the gradient of E = sum_i alpha_i |D_i|^2 / (2 Ds^3), D_i = y_{i+1} - 2 y_i +
// y_{i-1}, i.e. -(alpha_{i-1} D_{i-1} - 2 alpha_i D_i + alpha_{i+1} D_{i+1}) / Ds^3, which is
// Eq. (15) when alpha is uniform; spring i -> i+1 has k_s,i; node i damps with its own mass.
void add_profiled_forces(const Model& m, const State& s, Forces& f, int threads) {
  const int n = s.n_nodes();
  const double inv_ds3 = 1.0 / (m.delta_s * m.delta_s * m.delta_s);
  const double* x = s.nx.data();
  const double* y = s.ny.data();
  const double* alpha = m.alpha_node.data();
  parallel_for(threads, n, [&](int i) {
    const int im2 = (i + n - 2) % n, im1 = (i + n - 1) % n;
    const int ip1 = (i + 1) % n, ip2 = (i + 2) % n;
    const auto bend = [&](const double* c) {
      const double d_prev = c[im2] - 2.0 * c[im1] + c[i];
      const double d_here = c[im1] - 2.0 * c[i] + c[ip1];
      const double d_next = c[i] - 2.0 * c[ip1] + c[ip2];
      return -inv_ds3 * (alpha[im1] * d_prev - 2.0 * alpha[i] * d_here + alpha[ip1] * d_next);
    };
    double fx = bend(x), fy = bend(y);
    SpringLaw(m.k_s_spring[im1], m.delta_s).add(x[i] - x[im1], y[i] - y[im1], fx, fy);
    SpringLaw(m.k_s_spring[i], m.delta_s).add(x[i] - x[ip1], y[i] - y[ip1], fx, fy);
    const double damp = -m.m_nodes[i] * m.gamma_damp;  // Eq. (19)
    f.nx[i] += fx + damp * s.ux[i];
    f.ny[i] += fy + damp * s.uy[i];
  });
}

}  // namespace

void add_boundary_forces(const Model& m, const State& s, Forces& f, int threads) {
  if (m.profiled()) return add_profiled_forces(m, s, f, threads);
  const int n = s.n_nodes();
  const BendLaw bend(m);
  const SpringLaw spring(m);
  const DampLaw damp(m);
  const double* x = s.nx.data();
  const double* y = s.ny.data();
  parallel_for(threads, n, [&](int i) {
    const int im2 = (i + n - 2) % n, im1 = (i + n - 1) % n;
    const int ip1 = (i + 1) % n, ip2 = (i + 2) % n;
    double fx = bend.force(x[im2], x[im1], x[i], x[ip1], x[ip2]);
    double fy = bend.force(y[im2], y[im1], y[i], y[ip1], y[ip2]);
    spring.add(x[i] - x[im1], y[i] - y[im1], fx, fy);
    spring.add(x[i] - x[ip1], y[i] - y[ip1], fx, fy);
    fx += damp.force(s.ux[i]);
    fy += damp.force(s.uy[i]);
    f.nx[i] += fx;
    f.ny[i] += fy;
  });
}

}  // namespace boidloop
