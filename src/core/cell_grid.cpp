#include "core/cell_grid.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace boidloop {

int GridGeometry::cx(double x) const {
  const int c = static_cast<int>((x - x0) * inv_cell);
  return std::clamp(c, 0, nx - 1);
}

int GridGeometry::cy(double y) const {
  const int c = static_cast<int>((y - y0) * inv_cell);
  return std::clamp(c, 0, ny - 1);
}

namespace {
void extend(const std::vector<double>& v, double& lo, double& hi, int threads) {
  const int n = static_cast<int>(v.size());
  const double* a = v.data();
  double l = lo, h = hi;
  if (go_parallel(threads, n)) {
    // min and max are exact in any order: the same extent for any thread count.
#pragma omp parallel for num_threads(threads) reduction(min : l) reduction(max : h)
    for (int i = 0; i < n; ++i) l = std::min(l, a[i]), h = std::max(h, a[i]);
  } else {
    for (int i = 0; i < n; ++i) l = std::min(l, a[i]), h = std::max(h, a[i]);
  }
  lo = l, hi = h;
}
}  // namespace

Extent extent_of(const State& s, int threads) {
  Extent e;
  if (s.n_nodes() > 0) {
    e.xlo = e.xhi = s.nx[0];
    e.ylo = e.yhi = s.ny[0];
  } else if (s.n_boids() > 0) {
    e.xlo = e.xhi = s.x[0];
    e.ylo = e.yhi = s.y[0];
  }
  extend(s.x, e.xlo, e.xhi, threads);
  extend(s.nx, e.xlo, e.xhi, threads);
  extend(s.y, e.ylo, e.yhi, threads);
  extend(s.ny, e.ylo, e.yhi, threads);
  return e;
}

GridGeometry make_geometry(const Extent& e, double cutoff, int max_cells, int reach) {
  const double xlo = e.xlo, ylo = e.ylo, xhi = e.xhi, yhi = e.yhi;
  GridGeometry g;
  const double w = xhi - xlo, h = yhi - ylo;
  if (!std::isfinite(w) || !std::isfinite(h)) return g;  // checks stop the run before this matters
  g.reach = reach;
  double cell = cutoff / reach;
  // Grow the cell until the grid fits in max_cells; +1 because floor(w/cell) + 1 columns cover w.
  while ((std::floor(w / cell) + 1) * (std::floor(h / cell) + 1) > max_cells) cell *= 1.25;
  g.x0 = xlo;
  g.y0 = ylo;
  g.cell = cell;
  g.inv_cell = 1.0 / cell;
  g.nx = static_cast<int>(std::floor(w / cell)) + 1;
  g.ny = static_cast<int>(std::floor(h / cell)) + 1;
  return g;
}

void CellList::build(const GridGeometry& g, const std::vector<double>& x,
                     const std::vector<double>& y, int threads) {
  const int n = static_cast<int>(x.size());
  const int nc = g.n_cells();
  start.assign(static_cast<std::size_t>(nc) + 1, 0);
  index.resize(static_cast<std::size_t>(n));
  fill.resize(static_cast<std::size_t>(n));  // the cell of each particle
  int* cell_of = fill.data();
  parallel_for(threads, n, [&](int i) { cell_of[i] = g.cy(y[i]) * g.nx + g.cx(x[i]); });
  for (int i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  for (int c = 0; c < nc; ++c) start[c + 1] += start[c];
  // Scatter with start[c] as the cursor of cell c, which leaves start[c] = end of c; one shift
  // restores the starts.
  for (int i = 0; i < n; ++i) index[start[fill[i]]++] = i;
  for (int c = nc; c > 0; --c) start[c] = start[c - 1];
  start[0] = 0;
}

void SortedByCell::build(const GridGeometry& g, const std::vector<double>& x,
                         const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  index.resize(static_cast<std::size_t>(n));
  cell.resize(static_cast<std::size_t>(n));
  std::vector<std::int64_t> keys(static_cast<std::size_t>(n));  // cell, then index: unique
  for (int i = 0; i < n; ++i)
    keys[i] = static_cast<std::int64_t>(g.cy(y[i]) * g.nx + g.cx(x[i])) * n + i;
  std::sort(keys.begin(), keys.end());
  for (int k = 0; k < n; ++k)
    index[k] = static_cast<int>(keys[k] % n), cell[k] = static_cast<int>(keys[k] / n);
}

namespace {
// Copies v in the order of `sorted` (a CellList or a SortedByCell).
template <class Sorted>
void gather(const Sorted& cl, const std::vector<double>& v, std::vector<double>& out, int threads) {
  out.resize(v.size());
  parallel_for(threads, static_cast<int>(v.size()), [&](int k) { out[k] = v[cl.index[k]]; });
}

// Copies v in the order of `cl`, followed by kScanPadding entries no pair search can find.
void gather_padded(const CellList& cl, const std::vector<double>& v, std::vector<double>& out,
                   int threads) {
  out.resize(v.size() + kScanPadding);
  parallel_for(threads, static_cast<int>(v.size()), [&](int k) { out[k] = v[cl.index[k]]; });
  std::fill(out.end() - kScanPadding, out.end(), std::numeric_limits<double>::infinity());
}

// Copies (x, y) in the order of `cl`, as pairs.
void gather_pairs(const CellList& cl, const std::vector<double>& x, const std::vector<double>& y,
                  std::vector<v2d>& out, int threads) {
  out.resize(x.size());
  parallel_for(threads, static_cast<int>(x.size()), [&](int k) {
    out[k] = v2d{x[cl.index[k]], y[cl.index[k]]};
  });
}
}  // namespace

void NeighbourGrid::build(const Model& m, const State& s, int threads) {
  const int max_cells = 4 * (s.n_boids() + s.n_nodes()) + 64;
  const Extent e = extent_of(s, threads);
  geometry = make_geometry(e, m.cut_boid(), max_cells, 2);
  boids.build(geometry, s.x, s.y, threads);
  gather_padded(boids, s.x, bx, threads), gather_padded(boids, s.y, by, threads);
  gather_pairs(boids, s.x, s.y, bp, threads), gather_pairs(boids, s.vx, s.vy, bv, threads);

  fine = make_geometry(e, m.cut_interact(), max_cells, 1);
  nodes.build(fine, s.nx, s.ny);
  gather(nodes, s.nx, nx, 1), gather(nodes, s.ny, ny, 1);
}

}  // namespace boidloop
