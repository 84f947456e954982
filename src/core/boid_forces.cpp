#include "core/boid_forces.hpp"
#include "core/parallel.hpp"

#include <algorithm>

namespace boidloop {

namespace {

// Eq. (4) for pairs [lo, hi): force / r, zero beyond 2 d_repel (those pairs only align). No
// branch, so the loop vectorises; r is clamped where the pair is masked anyway.
void repel_range(const RepelLaw& law_in, const double* __restrict r2, double* __restrict k, int lo,
                 int hi) {
  const RepelLaw law = law_in;  // a local copy: the stores to k cannot alias it
  for (int p = lo; p < hi; ++p) {
    const bool near = r2[p] < law.cut2;
    const double v = law.over_r(std::sqrt(near ? r2[p] : law.cut2));
    k[p] = near ? v : 0.0;
  }
}

void repel_kernel(const RepelLaw& law, PairList& pairs, int threads) {
  const int n = pairs.size();
  pairs.k.resize(static_cast<std::size_t>(n));
  if (!go_parallel(threads, n)) return repel_range(law, pairs.r2.data(), pairs.k.data(), 0, n);
  const int chunk = 4096;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int lo = 0; lo < n; lo += chunk)
    repel_range(law, pairs.r2.data(), pairs.k.data(), lo, std::min(lo + chunk, n));
}

}  // namespace

void add_boid_forces(const Model& m, const NeighbourGrid& g, ForceScratch& s, Forces& f,
                     int threads) {
  const RepelLaw law(m);
  const double align2 = m.d_align * m.d_align;
  const double cut = m.cut_boid();
  PairList& pairs = s.boid_pairs;
  find_boid_pairs(g, cut * cut, pairs);
  repel_kernel(law, pairs, threads);

  // Newton's third law pair by pair. Pairs come grouped by their first boid i, whose sums stay
  // in registers; the partner j receives its share at once. Every boid thus receives its
  // contributions in pair order, the same for any thread count.
  const std::size_t nb = g.bx.size();
  s.fx.assign(nb, 0.0), s.fy.assign(nb, 0.0), s.wx.assign(nb, 0.0), s.wy.assign(nb, 0.0);
  s.n_align.assign(nb, 0);
  const double* vx = g.bvx.data();
  const double* vy = g.bvy.data();
  const double* x = g.bx.data();
  const double* y = g.by.data();
  for (std::size_t i = 0; i < nb; ++i) {
    double fxi = 0, fyi = 0, wxi = 0, wyi = 0;
    int ni = 0;
    for (int p = pairs.first[i]; p < pairs.first[i + 1]; ++p) {
      const int j = pairs.b[p];
      // The same subtraction as in find_boid_pairs, so the same bits as the r2 it measured.
      const double fx = pairs.k[p] * (x[i] - x[j]), fy = pairs.k[p] * (y[i] - y[j]);
      fxi += fx, fyi += fy;
      s.fx[j] -= fx, s.fy[j] -= fy;
      // Eq. (7): j != i and 0 < r < d_align. A 0/1 weight keeps the loop free of branches.
      const double w = pairs.r2[p] < align2 ? 1.0 : 0.0;
      const int iw = pairs.r2[p] < align2 ? 1 : 0;
      wxi += w * vx[j], wyi += w * vy[j], ni += iw;
      s.wx[j] += w * vx[i], s.wy[j] += w * vy[i], s.n_align[j] += iw;
    }
    s.fx[i] += fxi, s.fy[i] += fyi, s.wx[i] += wxi, s.wy[i] += wyi, s.n_align[i] += ni;
  }
  const int n = static_cast<int>(nb);
#pragma omp parallel for num_threads(threads) if (go_parallel(threads, n)) schedule(static)
  for (int k = 0; k < n; ++k) {
    double ax, ay;
    align_force(m, vx[k], vy[k], s.wx[k], s.wy[k], s.n_align[k] > 0, ax, ay);
    const int i = g.boids.index[k];
    f.bx[i] += ax + s.fx[k];
    f.by[i] += ay + s.fy[k];
  }
}

void add_boid_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  const RepelLaw law(m);
  const double align2 = m.d_align * m.d_align;
  for (int i = 0; i < s.n_boids(); ++i) {
    double wx = 0, wy = 0, fx = 0, fy = 0;
    int n_align = 0;
    for (int j = 0; j < s.n_boids(); ++j) {
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0) continue;  // i itself, or a coincident boid: no direction, no force
      if (r2 < align2) wx += s.vx[j], wy += s.vy[j], ++n_align;
      if (r2 < law.cut2) {
        const double k = law.over_r(std::sqrt(r2));
        fx += k * dx, fy += k * dy;
      }
    }
    double ax, ay;
    align_force(m, s.vx[i], s.vy[i], wx, wy, n_align > 0, ax, ay);
    f.bx[i] += ax + fx;
    f.by[i] += ay + fy;
  }
}

}  // namespace boidloop
