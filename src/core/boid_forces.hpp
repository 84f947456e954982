#pragma once
// Boid-boid forces: repel, Eq. (4), and align with self-propulsion, Eqs. (5)-(7).

#include "core/cell_grid.hpp"
#include "core/forces.hpp"

namespace boidloop {

/// Align and repel on every boid, pairs found through the grid; adds into f.bx, f.by.
void add_boid_forces(const Model& m, const NeighbourGrid& g, ForceScratch& scratch, Forces& f,
                     int threads);

/// The same over all pairs in index order, O(N^2): the reference the grid is tested against.
void add_boid_forces_all_pairs(const Model& m, const State& s, Forces& f);

}  // namespace boidloop
