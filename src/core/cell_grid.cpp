#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>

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

GridGeometry make_geometry(const State& s, double cutoff, int max_cells) {
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  if (s.n_nodes() > 0) {
    xlo = xhi = s.nx[0];
    ylo = yhi = s.ny[0];
  } else if (s.n_boids() > 0) {
    xlo = xhi = s.x[0];
    ylo = yhi = s.y[0];
  }
  extend(s.x, xlo, xhi);
  extend(s.nx, xlo, xhi);
  extend(s.y, ylo, yhi);
  extend(s.ny, ylo, yhi);
  GridGeometry g;
  const double w = xhi - xlo, h = yhi - ylo;
  if (!std::isfinite(w) || !std::isfinite(h)) return g;  // checks stop the run before this matters
  double cell = cutoff;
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
  cell.resize(static_cast<std::size_t>(n));
  std::vector<int>& of = cell;  // first holds each particle's cell, then each sorted slot's
  for (int i = 0; i < n; ++i) {
    of[i] = g.cy(y[i]) * g.nx + g.cx(x[i]);
    ++start[of[i] + 1];
  }
  for (int c = 0; c < nc; ++c) start[c + 1] += start[c];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < n; ++i) index[fill[of[i]]++] = i;
  for (int c = 0; c < nc; ++c)
    for (int k = start[c]; k < start[c + 1]; ++k) of[k] = c;
}

void NeighbourGrid::build(const Model& m, const State& s) {
  const double cutoff = std::max(m.cut_boid(), m.cut_interact());
  const int max_cells = 4 * (s.n_boids() + s.n_nodes()) + 64;
  geometry = make_geometry(s, cutoff, max_cells);
  boids.build(geometry, s.x, s.y);
  nodes.build(geometry, s.nx, s.ny);
  const std::size_t nb = s.x.size(), nn = s.nx.size();
  bx.resize(nb), by.resize(nb), bvx.resize(nb), bvy.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    const int i = boids.index[k];
    bx[k] = s.x[i], by[k] = s.y[i], bvx[k] = s.vx[i], bvy[k] = s.vy[i];
  }
  nx.resize(nn), ny.resize(nn);
  for (std::size_t k = 0; k < nn; ++k) {
    const int i = nodes.index[k];
    nx[k] = s.nx[i], ny[k] = s.ny[i];
  }
}

}  // namespace boidloop
