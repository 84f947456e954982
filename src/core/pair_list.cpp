#include "core/pair_list.hpp"

#include <algorithm>

namespace boidloop {

namespace {

// Makes room for `more` pairs beyond out.n.
inline void reserve_more(PairList& out, int more) {
  const std::size_t need = static_cast<std::size_t>(out.n) + static_cast<std::size_t>(more);
  if (need <= out.b.size()) return;
  const std::size_t cap = std::max(need, 2 * out.b.size());
  out.b.resize(cap), out.r2.resize(cap);
}

// Tests candidates b in [lo, hi) against the particle at (xa, ya), appending the close ones
// without a branch: each is written, and kept by advancing n only when it is close (mispredicted
// branches cost more than the stores).
inline void scan(PairList& out, double xa, double ya, int lo, int hi, const double* x,
                 const double* y, double cut2) {
  int n = out.n;
  int* b = out.b.data();
  double* r2s = out.r2.data();
  for (int j = lo; j < hi; ++j) {
    const double dx = xa - x[j], dy = ya - y[j];
    const double r2 = dx * dx + dy * dy;
    b[n] = j, r2s[n] = r2;
    n += (r2 < cut2) & (r2 > 0);
  }
  out.n = n;
}

}  // namespace

void find_boid_pairs(const NeighbourGrid& g, double cut2, PairList& out) {
  constexpr int kMaxReach = 8;
  out.n = 0;
  out.first.resize(g.bx.size() + 1);
  const GridGeometry& geo = g.geometry;
  const int reach = std::min(geo.reach, kMaxReach);
  const int* start = g.boids.start.data();
  const double* x = g.bx.data();
  const double* y = g.by.data();
  for (int cy = 0; cy < geo.ny; ++cy) {
    for (int cx = 0; cx < geo.nx; ++cx) {
      const int c = cy * geo.nx + cx;
      // Half the stencil: this row from the cell itself to `reach` cells east, then the `reach`
      // rows above from `reach` cells west to `reach` east; each a contiguous range of boids.
      const int x0 = std::max(cx - reach, 0), x1 = std::min(cx + reach, geo.nx - 1);
      const int east_hi = start[cy * geo.nx + x1 + 1];
      const int y1 = std::min(cy + reach, geo.ny - 1);
      // The rows north, found once per cell; room for every candidate of the cell at once.
      int lo[kMaxReach], hi[kMaxReach];
      int rows = 0, per_boid = east_hi - start[c];
      for (int ny = cy + 1; ny <= y1; ++ny, ++rows) {
        lo[rows] = start[ny * geo.nx + x0], hi[rows] = start[ny * geo.nx + x1 + 1];
        per_boid += hi[rows] - lo[rows];
      }
      reserve_more(out, (start[c + 1] - start[c]) * per_boid);
      for (int i = start[c]; i < start[c + 1]; ++i) {
        out.first[i] = out.n;
        scan(out, x[i], y[i], i + 1, east_hi, x, y, cut2);
        for (int r = 0; r < rows; ++r) scan(out, x[i], y[i], lo[r], hi[r], x, y, cut2);
      }
    }
  }
  out.first[g.bx.size()] = out.n;
}

void find_node_boid_pairs(const NeighbourGrid& g, double cut2, PairList& out) {
  out.n = 0;
  const GridGeometry& geo = g.fine;
  const int* bstart = g.fine_boids.start.data();
  const int n_nodes = static_cast<int>(g.nodes.index.size());
  out.first.resize(static_cast<std::size_t>(n_nodes) + 1);
  for (int k = 0; k < n_nodes; ++k) {
    out.first[k] = out.n;
    const int c = g.nodes.cell[k];
    const int cx = c % geo.nx, cy = c / geo.nx;
    const int x0 = std::max(cx - geo.reach, 0), x1 = std::min(cx + geo.reach, geo.nx - 1);
    const int y0 = std::max(cy - geo.reach, 0), y1 = std::min(cy + geo.reach, geo.ny - 1);
    for (int ny = y0; ny <= y1; ++ny) {
      // Cells x0..x1 of one row are consecutive, so their boids are one contiguous range.
      const int lo = bstart[ny * geo.nx + x0], hi = bstart[ny * geo.nx + x1 + 1];
      reserve_more(out, hi - lo);
      scan(out, g.nx[k], g.ny[k], lo, hi, g.fbx.data(), g.fby.data(), cut2);
    }
  }
  out.first[n_nodes] = out.n;
}

}  // namespace boidloop
