#pragma once
// The coarse grid's rows cut into blocks of consecutive rows, the units that the boid-boid forces
// share among threads. The cut depends on the grid alone, never on the thread count, so every
// block does the same work, in the same order, on one thread or many.

#include <vector>

#include "core/cell_grid.hpp"

namespace boidloop {

/// Boids per block: enough that a block's work outweighs handing it to a thread.
inline constexpr int kBlockBoids = 4096;

/// Rows per block, in units of the grid's reach: a block finds again the pairs between its first
/// `reach` rows and the rows below it (boid_forces.cpp), so these are at most an eighth of it.
inline constexpr int kBlockRowsPerReach = 8;

/// The least a block holds.
struct BlockCut {
  int boids = kBlockBoids;
  int rows_per_reach = kBlockRowsPerReach;
};

/// Row boundaries: block b holds rows [rows[b], rows[b+1]); rows.front() = 0, rows.back() = ny.
/// Every block holds at least cut.boids boids and cut.rows_per_reach * reach rows; a grid with
/// fewer in all is one block.
std::vector<int> row_blocks(const NeighbourGrid& g, BlockCut cut = {});

}  // namespace boidloop
