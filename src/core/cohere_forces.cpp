#include "core/cohere_forces.hpp"

#include <cmath>

#include "core/pair_list.hpp"
#include "core/parallel.hpp"

namespace boidloop {

namespace {

// The force on a boid of velocity (vx, vy) whose neighbours' offsets x_j - x_i sum to (sx, sy)
// over n of them.
void cohere_force(const Model& m, double vx, double vy, double sx, double sy, int n, double& fx,
                  double& fy) {
  fx = 0, fy = 0;
  if (n == 0) return;
  const double cx = sx / n, cy = sy / n;
  const double c = std::sqrt(cx * cx + cy * cy);
  if (c == 0) return;
  const double k = m.alpha_cohere * m.m_boid;
  fx = k * (cx / c - vx);  // v0 = 1
  fy = k * (cy / c - vy);
}

}  // namespace

void add_cohere_forces(const Model& m, const NeighbourGrid& g, ForceScratch& s, Forces& f,
                       int threads) {
  if (!m.cohesion()) return;
  PairList& pairs = s.cohere_pairs;
  find_boid_pairs(g, m.d_cohere * m.d_cohere, pairs);
  const int nb = g.n_boids();
  s.cohere_sums.assign(static_cast<std::size_t>(nb), v2d{0, 0});
  s.cohere_counts.assign(static_cast<std::size_t>(nb), 0);
  v2d* sums = s.cohere_sums.data();
  int* counts = s.cohere_counts.data();
  const v2d* pos = g.bp.data();
  const int n_first = static_cast<int>(pairs.first.size()) - 1;
  for (int l = 0; l < n_first; ++l) {
    const int i = pairs.a0 + l;
    for (int p = pairs.first[l]; p < pairs.first[l + 1]; ++p) {
      const int j = pairs.b[p];
      const v2d d = pos[j] - pos[i];
      sums[i] += d;
      sums[j] -= d;
      ++counts[i], ++counts[j];
    }
  }
  const v2d* vel = g.bv.data();
  parallel_for(threads, nb, [&](int i) {
    double fx, fy;
    cohere_force(m, vel[i][0], vel[i][1], sums[i][0], sums[i][1], counts[i], fx, fy);
    const int orig = g.boids.index[i];
    f.bx[orig] += fx;
    f.by[orig] += fy;
  });
}

void add_cohere_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  if (!m.cohesion()) return;
  const double cut2 = m.d_cohere * m.d_cohere;
  for (int i = 0; i < s.n_boids(); ++i) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int j = 0; j < s.n_boids(); ++j) {
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0 || r2 >= cut2) continue;  // i itself, a coincident boid, or beyond d_cohere
      sx += dx, sy += dy, ++n;
    }
    double fx, fy;
    cohere_force(m, s.vx[i], s.vy[i], sx, sy, n, fx, fy);
    f.bx[i] += fx;
    f.by[i] += fy;
  }
}

}  // namespace boidloop
