#include "core/cell_grid.hpp"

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
void extend(const std::vector<double>& v, double& lo, double& hi) {
  for (double a : v) {
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
}
}  // namespace

Extent extent_of(const State& s) {
  Extent e;
  if (s.n_nodes() > 0) {
    e.xlo = e.xhi = s.nx[0];
    e.ylo = e.yhi = s.ny[0];
  } else if (s.n_boids() > 0) {
    e.xlo = e.xhi = s.x[0];
    e.ylo = e.yhi = s.y[0];
  }
  extend(s.x, e.xlo, e.xhi);
  extend(s.nx, e.xlo, e.xhi);
  extend(s.y, e.ylo, e.yhi);
  extend(s.ny, e.ylo, e.yhi);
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
                     const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  const int nc = g.n_cells();
  start.assign(static_cast<std::size_t>(nc) + 1, 0);
  index.resize(static_cast<std::size_t>(n));
  fill.resize(static_cast<std::size_t>(n));  // the cell of each particle
  for (int i = 0; i < n; ++i) {
    fill[i] = g.cy(y[i]) * g.nx + g.cx(x[i]);
    ++start[fill[i] + 1];
  }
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
void gather(const Sorted& cl, const std::vector<double>& v, std::vector<double>& out) {
  out.resize(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[cl.index[k]];
}

// Copies v in the order of `cl`, followed by kScanPadding entries no pair search can find.
void gather_padded(const CellList& cl, const std::vector<double>& v, std::vector<double>& out) {
  out.resize(v.size() + kScanPadding);
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[cl.index[k]];
  std::fill(out.end() - kScanPadding, out.end(), std::numeric_limits<double>::infinity());
}

// Copies (x, y) in the order of `cl`, as pairs.
void gather_pairs(const CellList& cl, const std::vector<double>& x, const std::vector<double>& y,
                  std::vector<v2d>& out) {
  out.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) out[k] = v2d{x[cl.index[k]], y[cl.index[k]]};
}
}  // namespace

void NeighbourGrid::build(const Model& m, const State& s) {
  const int max_cells = 4 * (s.n_boids() + s.n_nodes()) + 64;
  const Extent e = extent_of(s);
  geometry = make_geometry(e, m.cut_boid(), max_cells, 2);
  boids.build(geometry, s.x, s.y);
  gather_padded(boids, s.x, bx), gather_padded(boids, s.y, by);
  gather_pairs(boids, s.x, s.y, bp), gather_pairs(boids, s.vx, s.vy, bv);

  fine = make_geometry(e, m.cut_interact(), max_cells, 1);
  nodes.build(fine, s.nx, s.ny);
  gather(nodes, s.nx, nx), gather(nodes, s.ny, ny);
}

}  // namespace boidloop
