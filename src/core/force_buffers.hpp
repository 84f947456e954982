#pragma once
// The buffers the force functions add into, and the scratch they keep between steps. Every force
// function is pure: it reads the State (through the NeighbourGrid's copies) and adds into a Forces
// buffer; only the integrator changes a position or a velocity. Each particle sums its own
// neighbours in a fixed order, so the result does not depend on the number of threads.

#include <vector>

#include "core/pair_list.hpp"
#include "core/simd.hpp"

namespace boidloop {

struct Forces {
  std::vector<double> bx, by;                             // on boids
  std::vector<double> nx, ny;                             // on nodes
  void reset(int n_boids, int n_nodes, int threads = 1);  // resize and zero
};

/// What each boid (in cell order) gathers from its pairs: the repel force (fx, fy) and the
/// velocity sum w of Eq. (7) (wx, wy), as one vector, so that a pair updates its partner with one
/// load, one add and one store.
struct BoidSums {
  v4d fw;  // fx, fy, wx, wy
};

/// Scratch of the pair forces, kept between steps to avoid allocation.
struct ForceScratch {
  // Per block of rows (row_blocks): its own pairs, and those joining it to the rows below (each
  // list keeps its size from step to step: one list for both would regrow, and zero, every step).
  std::vector<PairList> boid_pairs, pairs_from_below;
  PairList node_pairs;
  std::vector<BoidSums> sums;
  std::vector<unsigned char> aligns;  // 1 where a boid has a neighbour within d_align (Eq. 7)
  // Cohesion (cohere_forces.hpp): its pairs, and each boid's sum of x_j - x_i and count.
  PairList cohere_pairs;
  std::vector<v2d> cohere_sums;
  std::vector<int> cohere_counts;
  // Self-repulsion (self_repel_forces.hpp): the nodes binned in cells of its cutoff.
  CellList self_repel_cells;
};

/// The turns of the rotational noise in one step (core/integrator.hpp), by the boids' initial
/// index: cos and sin of each angle, kept between steps to avoid allocation.
struct NoiseScratch {
  std::vector<double> cos_turn, sin_turn;
};

}  // namespace boidloop
