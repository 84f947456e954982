#include "core/boundary_forces.hpp"
#include "core/force_laws.hpp"
#include "core/parallel.hpp"

namespace boidloop {

void add_boundary_forces(const Model& m, const State& s, Forces& f, int threads) {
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
