#pragma once
// Every pair of particles closer than a cutoff, each found once, in a fixed order. Forces are
// computed once per pair in a loop without branches (no dependency between pairs), then added to
// both particles in pair order: Newton's third law holds exactly, and each particle receives its
// contributions in the same order for any thread count.

#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"

namespace boidloop {

struct PairList {
  // Pair p joins a (first set; the pairs are grouped by a, see `first`) and b[p] (second set),
  // both sorted positions in the grid; r2[p] = |x_a - x_b|^2 > 0. The arrays are kept at
  // capacity; only the first n are pairs.
  std::vector<int> b;
  std::vector<double> r2;
  std::vector<double> k;   // force / r of the pair, filled by the force kernel
  std::vector<int> first;  // pairs of a = a0 + i are first[i] .. first[i+1]: grouped by a
  int a0 = 0;              // the first a of the list
  int n = 0;
  std::vector<std::int64_t> sort_keys;  // scratch of find_node_boid_pairs
  std::vector<int> scratch_b;
  std::vector<double> scratch_r2;
  int size() const { return n; }
};

/// Boid-boid pairs with 0 < r^2 < cut2, each unordered pair once (half stencil: the rest of the
/// own row up to `reach` cells east, then the `reach` rows north), in cell order: those whose
/// first boid lies in the coarse grid's rows [row_lo, row_hi), or in every row. The lists of
/// consecutive row ranges, one after the other, are the list of their union.
void find_boid_pairs(const NeighbourGrid& g, double cut2, int row_lo, int row_hi, PairList& out);
inline void find_boid_pairs(const NeighbourGrid& g, double cut2, PairList& out) {
  find_boid_pairs(g, cut2, 0, g.geometry.ny, out);
}

/// The pairs that join the first `reach` rows of [row_lo, row_hi) to the rows below row_lo, seen
/// from above: a = the boid in the block (grouped by a, from a0 = the block's first boid), b =
/// its partner below, rows upwards and in cell order within a row, each with the r^2 that
/// find_boid_pairs over the rows below measured for it. Empty when row_lo = 0.
void find_boid_pairs_from_below(const NeighbourGrid& g, double cut2, int row_lo, int row_hi,
                                PairList& out);

/// Node-boid pairs (a = node, at its position in g.nodes; b = boid, at its position in the grid's
/// cell order) with 0 < r^2 < cut2, nodes in fine cell order, and each node's boids in fine cell
/// order too (by fine cell, then by id).
void find_node_boid_pairs(const NeighbourGrid& g, double cut2, PairList& out);

}  // namespace boidloop
