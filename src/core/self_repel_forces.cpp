#include "core/self_repel_forces.hpp"

#include <algorithm>
#include <cmath>

#include "core/portable_math.hpp"

namespace boidloop {

namespace {

// Eq. (20)'s law with the self-repulsion's constants, as force / r: f e^{-r/d} / r.
struct SelfRepelLaw {
  double f, inv_d, cut2;
  explicit SelfRepelLaw(const Model& m)
      : f(m.f_self_repel),
        inv_d(1.0 / m.d_self_repel),
        cut2(m.cut_self_repel() * m.cut_self_repel()) {}
  double over_r(double r) const { return f * pmath::exp_negative(-r * inv_d) / r; }
};

// Adds the pair (i, j) when it is close enough and far enough apart along the loop.
void add_pair(const SelfRepelLaw& law, const State& s, int i, int j, Forces& f) {
  if (loop_separation(i, j, s.n_nodes()) < kSelfRepelMinSeparation) return;
  const double dx = s.nx[i] - s.nx[j], dy = s.ny[i] - s.ny[j];
  const double r2 = dx * dx + dy * dy;
  if (r2 == 0 || r2 >= law.cut2) return;  // coincident nodes have no direction
  const double k = law.over_r(std::sqrt(r2));
  f.nx[i] += k * dx, f.ny[i] += k * dy;
  f.nx[j] -= k * dx, f.ny[j] -= k * dy;
}

// The bounding box of the nodes alone (the boids play no part here).
Extent node_extent(const State& s) {
  Extent e{s.nx[0], s.nx[0], s.ny[0], s.ny[0]};
  for (int i = 1; i < s.n_nodes(); ++i) {
    e.xlo = std::min(e.xlo, s.nx[i]), e.xhi = std::max(e.xhi, s.nx[i]);
    e.ylo = std::min(e.ylo, s.ny[i]), e.yhi = std::max(e.yhi, s.ny[i]);
  }
  return e;
}

}  // namespace

void add_self_repel_forces(const Model& m, const State& s, CellList& cells, Forces& f) {
  const int n = s.n_nodes();
  if (!m.self_repulsion() || n == 0) return;
  const SelfRepelLaw law(m);
  // Cells of the cutoff (reach 1): every pair lies in neighbouring cells. At most 4 N + 64 cells,
  // as the step's grids, so a loop stretched far keeps the work O(N).
  const GridGeometry g = make_geometry(node_extent(s), m.cut_self_repel(), 4 * n + 64);
  cells.build(g, s.nx, s.ny);
  for (int i = 0; i < n; ++i) {
    const int cx = g.cx(s.nx[i]), cy = g.cy(s.ny[i]);
    for (int row = std::max(cy - 1, 0); row <= std::min(cy + 1, g.ny - 1); ++row)
      for (int col = std::max(cx - 1, 0); col <= std::min(cx + 1, g.nx - 1); ++col) {
        const int c = row * g.nx + col;
        for (int p = cells.start[c]; p < cells.start[c + 1]; ++p)
          if (cells.index[p] > i) add_pair(law, s, i, cells.index[p], f);  // each pair once
      }
  }
}

void add_self_repel_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  if (!m.self_repulsion()) return;
  const SelfRepelLaw law(m);
  for (int i = 0; i < s.n_nodes(); ++i)
    for (int j = i + 1; j < s.n_nodes(); ++j) add_pair(law, s, i, j, f);
}

}  // namespace boidloop
