#include "core/cell_grid.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace boidloop {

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

// Grows e to hold the points (x[i], y[i]): on threads, both coordinates in one parallel region.
void extend(const std::vector<double>& x, const std::vector<double>& y, Extent& e, int threads) {
  const int n = static_cast<int>(x.size());
  if (!go_parallel(threads, n)) {
    min_max(x.data(), n, e.xlo, e.xhi);
    min_max(y.data(), n, e.ylo, e.yhi);
    return;
  }
  constexpr int chunk = 4096;
  const int n_chunks = (n + chunk - 1) / chunk;
  double xlo = e.xlo, xhi = e.xhi, ylo = e.ylo, yhi = e.yhi;
#pragma omp parallel for num_threads(threads) reduction(min : xlo, ylo) reduction(max : xhi, yhi)
  for (int c = 0; c < n_chunks; ++c) {
    const int len = std::min(chunk, n - c * chunk);
    min_max(x.data() + c * chunk, len, xlo, xhi);
    min_max(y.data() + c * chunk, len, ylo, yhi);
  }
  e = Extent{xlo, xhi, ylo, yhi};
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
  extend(s.x, s.y, e, threads);
  extend(s.nx, s.ny, e, threads);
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
                     const std::vector<double>& y, int threads, const int* order) {
  const int n = static_cast<int>(x.size());
  const int nc = g.n_cells();
  index.resize(static_cast<std::size_t>(n));
  fill.resize(static_cast<std::size_t>(n));  // the cell of each particle
  int* cell_of = fill.data();
  parallel_for(threads, n, [&](int i) { cell_of[i] = g.cy(y[i]) * g.nx + g.cx(x[i]); });
  start.assign(static_cast<std::size_t>(nc) + 1, 0);
  for (int i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  for (int c = 0; c < nc; ++c) start[c + 1] += start[c];
  // Scatter with start[c] as the cursor of cell c, which leaves start[c] = end of c; one shift
  // restores the starts.
  if (order == nullptr) {
    for (int i = 0; i < n; ++i) index[start[cell_of[i]]++] = i;
  } else {
    for (int k = 0; k < n; ++k) index[start[cell_of[order[k]]]++] = order[k];
  }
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
  // Keys (the cell in the high 32 bits, then the index: no division takes them apart) are
  // unique, so any sort gives the same order. They start in the last call's order: nodes move
  // little between steps, so few keys are out of place and an insertion sort is linear; a start
  // with many out of place takes a full sort instead.
  keys_.resize(static_cast<std::size_t>(n));
  int descents = 0;
  for (int k = 0; k < n; ++k) {
    const int i = index[k];
    keys_[k] = static_cast<std::int64_t>(g.cy(y[i]) * g.nx + g.cx(x[i])) << 32 | i;
    descents += k > 0 && keys_[k] < keys_[k - 1];
  }
  if (descents > 8 + n / 16) {
    std::sort(keys_.begin(), keys_.end());
  } else {
    for (int k = 1; k < n; ++k)
      for (int j = k; j > 0 && keys_[j] < keys_[j - 1]; --j) std::swap(keys_[j], keys_[j - 1]);
  }
  for (int k = 0; k < n; ++k)
    index[k] = static_cast<int>(keys_[k] & 0xffffffff), cell[k] = static_cast<int>(keys_[k] >> 32);
}

namespace {
// Copies v in the order of `sorted`.
void gather(const SortedByCell& sorted, const std::vector<double>& v, std::vector<double>& out) {
  out.resize(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[sorted.index[k]];
}

// The boids' coordinates and velocities in the order of `cl`: bx, by (followed by kScanPadding
// entries no pair search can find), and bp, bv as pairs; one pass, one parallel region.
void gather_boids(const CellList& cl, const State& s, NeighbourGrid& g, int threads) {
  const int n = s.n_boids();
  g.bx.resize(static_cast<std::size_t>(n) + kScanPadding);
  g.by.resize(static_cast<std::size_t>(n) + kScanPadding);
  g.bp.resize(static_cast<std::size_t>(n));
  g.bv.resize(static_cast<std::size_t>(n));
  parallel_for(threads, n, [&](int k) {
    const int i = cl.index[k];
    g.bx[k] = s.x[i], g.by[k] = s.y[i];
    g.bp[k] = v2d{s.x[i], s.y[i]};
    g.bv[k] = v2d{s.vx[i], s.vy[i]};
  });
  const double far = std::numeric_limits<double>::infinity();
  std::fill(g.bx.end() - kScanPadding, g.bx.end(), far);
  std::fill(g.by.end() - kScanPadding, g.by.end(), far);
}
}  // namespace

namespace {
// Reorders each cell's boids by id and lists the ids: an insertion sort that runs over the boids of
// many cells at once, each boid moving back only within its own cell (cl.fill holds the cell of
// each particle). Most boids stay in the cell they had, in id order already, so the test that
// moves one back almost never passes; a loop per cell, over a boid or two, would mispredict its
// end at nearly every cell.
void order_cells_by_id(const int* id, CellList& cl, std::vector<int>& ids, int threads) {
  const int n = static_cast<int>(cl.index.size());
  ids.resize(static_cast<std::size_t>(n));
  int* index = cl.index.data();
  if (id == nullptr) {
    for (int k = 0; k < n; ++k) ids[k] = index[k];
    return;
  }
  const int* start = cl.start.data();
  const int* cell_of = cl.fill.data();
  constexpr int kCellsAtOnce = 4096;
  const int nc = static_cast<int>(cl.start.size()) - 1;
  parallel_pieces(threads, (nc + kCellsAtOnce - 1) / kCellsAtOnce, n, [&](int chunk) {
    const int k_end = start[std::min((chunk + 1) * kCellsAtOnce, nc)];
    for (int k = start[chunk * kCellsAtOnce] + 1; k < k_end; ++k) {
      const int moving = index[k], key = id[moving], lo = start[cell_of[moving]];
      int j = k;
      // Both tests at once, without a branch between them: the second reads index[j - 1] while
      // j > lo, and index[j] itself (to no effect) once j = lo.
      while ((j > lo) & (id[index[j - (j > lo)]] > key)) index[j] = index[j - 1], --j;
      index[j] = moving;
    }
  });
  parallel_for(threads, n, [&](int k) { ids[k] = id[index[k]]; });
}
}  // namespace

void NeighbourGrid::build(const Model& m, const State& s, int threads, const int* id) {
  const int max_cells = 4 * (s.n_boids() + s.n_nodes()) + 64;
  const Extent e = extent_of(s, threads);
  geometry = make_geometry(e, m.cut_grid(), max_cells, 2);
  if (id != nullptr && s.n_boids() <= kSortByIdMax) {
    // Binning the boids in the order of their ids leaves every cell ordered by id at once.
    by_id.resize(static_cast<std::size_t>(s.n_boids()));
    for (int i = 0; i < s.n_boids(); ++i) by_id[id[i]] = i;
    boids.build(geometry, s.x, s.y, threads, by_id.data());
    ids.resize(by_id.size());
    for (int k = 0; k < s.n_boids(); ++k) ids[k] = id[boids.index[k]];
  } else {
    boids.build(geometry, s.x, s.y, threads);
    order_cells_by_id(id, boids, ids, threads);
  }
  gather_boids(boids, s, *this, threads);

  fine = make_geometry(e, m.cut_interact(), max_cells, 1);
  nodes.build(fine, s.nx, s.ny);
  gather(nodes, s.nx, nx), gather(nodes, s.ny, ny);
}

}  // namespace boidloop
