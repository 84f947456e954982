#pragma once
// Node-boid forces, Eq. (20): every pair closer than 3 d_interact repels with F_interact e^{-r/d},
// equal and opposite.

#include "core/cell_grid.hpp"
#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

/// Node-boid forces on every boid and every node, pairs found through the grid; adds into f.
void add_interact_forces(const Model& m, const NeighbourGrid& g, ForceScratch& scratch, Forces& f,
                         int threads);

/// The same over all pairs in index order, O(N_boids N_nodes): the test reference.
void add_interact_forces_all_pairs(const Model& m, const State& s, Forces& f);

}  // namespace boidloop
