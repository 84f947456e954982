#pragma once
// Self-repulsion of the loop (docs/model.md, Extensions; not in the paper): nodes i, j at least
// 3 apart along the loop push apart with the law of Eq. (20), f_self_repel e^{-r/d} for
// r < 3 d with d = d_self_repel, equal and opposite, so that the walls of a folding loop do not
// pass through each other. Nearer neighbours are left to the springs and bending.

#include "core/cell_grid.hpp"
#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

/// How far apart along the loop (in nodes, either way round) two nodes must be to repel.
inline constexpr int kSelfRepelMinSeparation = 3;

/// The number of nodes between i and j along a loop of n nodes, the shorter way round.
inline int loop_separation(int i, int j, int n) {
  const int k = i > j ? i - j : j - i;
  return k < n - k ? k : n - k;
}

/// Self-repulsion forces on every node, pairs found through a cell grid over the nodes (cells of
/// the cutoff 3 d_self_repel): O(N_nodes) per step. Pairs are added in the order of their first
/// node, on one thread. Adds into f.nx, f.ny; nothing when d_self_repel = 0.
void add_self_repel_forces(const Model& m, const State& s, CellList& cells, Forces& f);

/// The same over all pairs in index order, O(N_nodes^2): the test reference.
void add_self_repel_forces_all_pairs(const Model& m, const State& s, Forces& f);

}  // namespace boidloop
