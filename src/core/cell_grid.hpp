#pragma once
// A uniform cell grid over the current extent of all particles, rebuilt every step. Cells are at
// least as wide as the largest cutoff, so every interacting pair lies in the same or an adjacent
// cell. When a cutoff spans the whole loop the grid has one or two cells per side and the search
// becomes all-pairs, still correct.

#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

struct GridGeometry {
  double x0 = 0, y0 = 0;  // lower-left corner
  double cell = 1, inv_cell = 1;
  int nx = 1, ny = 1;
  int n_cells() const { return nx * ny; }
  int cx(double x) const;  // column of x, clamped to [0, nx)
  int cy(double y) const;
};

/// The grid of square cells of side >= `cutoff` covering every boid and node of `s`, with at most
/// `max_cells` cells (cells grow beyond `cutoff` to respect it).
GridGeometry make_geometry(const State& s, double cutoff, int max_cells);

/// Particles binned by cell with a stable counting sort: the particles of cell c are
/// index[start[c] .. start[c+1]) in increasing particle order.
struct CellList {
  std::vector<int> start;  // n_cells + 1
  std::vector<int> index;  // particle index at each sorted position
  std::vector<int> cell;   // cell of each sorted position
  void build(const GridGeometry& g, const std::vector<double>& x, const std::vector<double>& y);
};

/// The neighbour structure a step needs: the geometry, boids and nodes binned, and copies of the
/// boid and node coordinates in cell order so that the inner loops read memory in sequence.
struct NeighbourGrid {
  GridGeometry geometry;
  CellList boids, nodes;
  std::vector<double> bx, by, bvx, bvy;  // boids in cell order
  std::vector<double> nx, ny;            // nodes in cell order

  void build(const Model& m, const State& s);
};

}  // namespace boidloop
