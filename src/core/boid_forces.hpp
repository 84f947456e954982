#pragma once
// Boid-boid forces: repel, Eq. (4), and align with self-propulsion, Eqs. (5)-(7).

#include "core/cell_grid.hpp"
#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/row_blocks.hpp"

namespace boidloop {

/// Align and repel on every boid, pairs found through the grid; adds into f.bx, f.by. The work is
/// cut into blocks of rows (row_blocks), shared among `threads`; the bits are the same for any
/// thread count and any cut.
void add_boid_forces(const Model& m, const NeighbourGrid& g, ForceScratch& scratch, Forces& f,
                     int threads, BlockCut cut = {});

/// The same over all pairs in index order, O(N^2): the reference the grid is tested against.
void add_boid_forces_all_pairs(const Model& m, const State& s, Forces& f);

}  // namespace boidloop
