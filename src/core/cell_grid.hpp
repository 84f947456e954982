#pragma once
// A uniform cell grid over the current extent of all particles, rebuilt every step. A cutoff spans
// at most `reach` cells (cells are at least cutoff / reach wide), so every interacting pair lies
// within `reach` cells of each other in both directions. reach = 2 searches 25% less area than
// reach = 1 for the same pairs. When a cutoff spans the whole loop the grid has a few cells per
// side and the search becomes all-pairs, still correct.

#include <cstdint>
#include <vector>

#include "core/model.hpp"
#include "core/simd.hpp"
#include "core/state.hpp"

namespace boidloop {

struct GridGeometry {
  double x0 = 0, y0 = 0;  // lower-left corner
  double cell = 1, inv_cell = 1;
  int nx = 1, ny = 1;
  int reach = 1;  // a cutoff spans at most this many cells
  int n_cells() const { return nx * ny; }
  int cx(double x) const { return clamp_cell(static_cast<int>((x - x0) * inv_cell), nx); }
  int cy(double y) const { return clamp_cell(static_cast<int>((y - y0) * inv_cell), ny); }
  // The column (row) of x (y), clamped to [0, n): inline, as the pair searches call it per node.
  static int clamp_cell(int c, int n) { return c < 0 ? 0 : c >= n ? n - 1 : c; }
};

/// The bounding box of every boid and node.
struct Extent {
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
};
Extent extent_of(const State& s, int threads = 1);

/// The grid of square cells of side >= cutoff / reach covering `e`, with at most `max_cells`
/// cells (cells grow to respect it).
GridGeometry make_geometry(const Extent& e, double cutoff, int max_cells, int reach = 1);
inline GridGeometry make_geometry(const State& s, double cutoff, int max_cells, int reach = 1) {
  return make_geometry(extent_of(s), cutoff, max_cells, reach);
}

/// Particles binned by cell with a stable counting sort: the particles of cell c are
/// index[start[c] .. start[c+1]) in increasing particle order, or in the order in which they
/// appear in `order` (a permutation of the particles) where one is given.
struct CellList {
  std::vector<int> start;  // n_cells + 1
  std::vector<int> index;  // particle index at each sorted position
  std::vector<int> fill;   // the cell of each particle (the counting sort's keys)
  /// The same lists for any thread count (the cells on threads, the counting sort on one).
  void build(const GridGeometry& g, const std::vector<double>& x, const std::vector<double>& y,
             int threads = 1, const int* order = nullptr);
};

/// Entries past the end of the cell-ordered coordinate copies (bx, by), far from every particle,
/// so that the pair search may read a few lanes past a range and find nothing there.
inline constexpr int kScanPadding = 4;

/// Up to this many boids, NeighbourGrid bins them in the order of their ids, which leaves every
/// cell ordered by id at once (its reads and writes in random order stay in cache, on one
/// thread); above it, in the order in which they are stored, cell order since the last step, and
/// then sorts each cell by id on all threads. Both give the same grid.
inline constexpr int kSortByIdMax = 16384;

/// Particles in the order of their cells, cell by cell and by index within a cell (the order of
/// CellList::index), without the per-cell ranges: for the few nodes on a fine grid whose cells
/// outnumber them.
struct SortedByCell {
  std::vector<int> index;  // particle index at each sorted position
  std::vector<int> cell;   // the cell of each sorted position
  void build(const GridGeometry& g, const std::vector<double>& x, const std::vector<double>& y);

 private:
  std::vector<std::int64_t> keys_;  // scratch, in sorted order
};

/// The neighbour structure a step needs, with copies of the coordinates in cell order so that the
/// inner loops read memory in sequence: a grid with cells of half the boid-boid cutoff (reach 2)
/// for every pair search, and the nodes in the order of a fine grid with cells of the node-boid
/// cutoff, 3 d_interact, which fixes the order of the node-boid pairs.
struct NeighbourGrid {
  GridGeometry geometry;       // cell >= max(d_align, 2 d_repel) / 2
  CellList boids;              // within a cell, boids by id (below)
  std::vector<int> ids;        // the id of each boid in cell order: its index in the initial state
  std::vector<double> bx, by;  // boids in cell order (+ padding): for the pair search,
  std::vector<v2d> bp, bv;     // and positions and velocities as (x, y) pairs for the pair sums

  GridGeometry fine;           // cell >= 3 d_interact
  SortedByCell nodes;          // nodes in fine cell order
  std::vector<double> nx, ny;  // their positions in that order
  std::vector<int> by_id;      // scratch: the boids of the state in the order of their ids

  /// Rebuilds everything from `s`; the same result for any thread count. `id` gives each boid
  /// of `s` its id (null: its index), which orders the boids within a cell, so that the order of
  /// every sum depends on where the boids are and who they are, not on where `s` stores them.
  void build(const Model& m, const State& s, int threads = 1, const int* id = nullptr);
  int n_boids() const { return static_cast<int>(bp.size()); }
};

}  // namespace boidloop
