#include "core/cell_grid.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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
// lo = min(lo, a[0..n)), hi = max(hi, ...), four lanes at a time (min and max are exact, so the
// lanes may take the entries in any order).
void min_max(const double* a, int n, double& lo, double& hi) {
  v4d l = {lo, lo, lo, lo}, h = {hi, hi, hi, hi};
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    v4d v;
    std::memcpy(&v, a + i, sizeof v);
    l = v < l ? v : l;
    h = v > h ? v : h;
  }
  for (int k = 0; k < 4; ++k) lo = std::min(lo, l[k]), hi = std::max(hi, h[k]);
  for (; i < n; ++i) lo = std::min(lo, a[i]), hi = std::max(hi, a[i]);
}

void extend(const std::vector<double>& v, double& lo, double& hi, int threads) {
  const int n = static_cast<int>(v.size());
  const double* a = v.data();
  if (!go_parallel(threads, n)) return min_max(a, n, lo, hi);
  constexpr int chunk = 4096;
  const int n_chunks = (n + chunk - 1) / chunk;
  double l = lo, h = hi;
#pragma omp parallel for num_threads(threads) reduction(min : l) reduction(max : h)
  for (int c = 0; c < n_chunks; ++c) min_max(a + c * chunk, std::min(chunk, n - c * chunk), l, h);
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
  if (static_cast<int>(index.size()) != n) {
    index.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) index[i] = i;
  }
  cell.resize(static_cast<std::size_t>(n));
  // Keys (cell, then index) are unique, so any sort gives the same order. They start in the
  // last call's order: nodes move little between steps, so few keys are out of place and an
  // insertion sort is linear; a start with many out of place takes a full sort instead.
  keys_.resize(static_cast<std::size_t>(n));
  int descents = 0;
  for (int k = 0; k < n; ++k) {
    const int i = index[k];
    keys_[k] = static_cast<std::int64_t>(g.cy(y[i]) * g.nx + g.cx(x[i])) * n + i;
    descents += k > 0 && keys_[k] < keys_[k - 1];
  }
  if (descents > 8 + n / 16) {
    std::sort(keys_.begin(), keys_.end());
  } else {
    for (int k = 1; k < n; ++k)
      for (int j = k; j > 0 && keys_[j] < keys_[j - 1]; --j) std::swap(keys_[j], keys_[j - 1]);
  }
  for (int k = 0; k < n; ++k)
    index[k] = static_cast<int>(keys_[k] % n), cell[k] = static_cast<int>(keys_[k] / n);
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
