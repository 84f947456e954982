#pragma once
// Cohesion (docs/model.md, Extensions; not in the paper): each boid steers towards the mean
// position of the boids within d_cohere.

#include "core/cell_grid.hpp"
#include "core/force_buffers.hpp"
#include "core/model.hpp"

namespace boidloop {

/// F_i = alpha_cohere m_boid (v0 c_hat_i - v_i), c_i = (mean of x_j over j != i with
/// 0 < r_ij < d_cohere) - x_i; nothing where there is no such j or c_i = 0. Pairs through the grid
/// (built with m.cut_grid(), which covers d_cohere when cohesion is on), added in pair order on
/// one thread: the same bits for any thread count. Adds into f.bx, f.by; nothing when
/// alpha_cohere = 0.
void add_cohere_forces(const Model& m, const NeighbourGrid& g, ForceScratch& scratch, Forces& f,
                       int threads);

/// The same over all pairs in index order, O(N^2): the reference the grid is tested against.
void add_cohere_forces_all_pairs(const Model& m, const State& s, Forces& f);

}  // namespace boidloop
