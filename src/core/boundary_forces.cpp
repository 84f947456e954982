#include "core/boundary_forces.hpp"
#include "core/parallel.hpp"

namespace boidloop {

namespace {

// Eq. (18), the spring to neighbour j: -k_s (r - Delta s) (y_i - y_j) / r. Coincident nodes have no
// direction and exert nothing.
inline void spring(const Model& m, double dx, double dy, double& fx, double& fy) {
  const double r = std::sqrt(dx * dx + dy * dy);
  if (r == 0) return;
  const double k = -m.k_s * (r - m.delta_s) / r;
  fx += k * dx;
  fy += k * dy;
}

}  // namespace

void add_boundary_forces(const Model& m, const State& s, Forces& f, int threads) {
  const int n = s.n_nodes();
  // Eq. (15) with the fixed rest Delta s (docs/model.md), not the current segment length.
  const double bend = -m.alpha_bend / (m.delta_s * m.delta_s * m.delta_s);
  const double damp = -m.m_node * m.gamma_damp;  // Eq. (19)
  const double* x = s.nx.data();
  const double* y = s.ny.data();
  parallel_for(threads, n, [&](int i) {
    const int im2 = (i + n - 2) % n, im1 = (i + n - 1) % n;
    const int ip1 = (i + 1) % n, ip2 = (i + 2) % n;
    double fx = bend * (x[im2] - 4.0 * x[im1] + 6.0 * x[i] - 4.0 * x[ip1] + x[ip2]);
    double fy = bend * (y[im2] - 4.0 * y[im1] + 6.0 * y[i] - 4.0 * y[ip1] + y[ip2]);
    spring(m, x[i] - x[im1], y[i] - y[im1], fx, fy);
    spring(m, x[i] - x[ip1], y[i] - y[ip1], fx, fy);
    fx += damp * s.ux[i];
    fy += damp * s.uy[i];
    f.nx[i] += fx;
    f.ny[i] += fy;
  });
}

}  // namespace boidloop
