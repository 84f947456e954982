#pragma once
// The coarse grid's rows cut into blocks of consecutive rows, the units that the boid-boid forces
// share among threads. The cut depends on the grid alone, never on the thread count, so every
// block does the same work, in the same order, on one thread or many.

#include <vector>

#include "core/cell_grid.hpp"

namespace boidloop {

/// Boids per block: enough that a block's work outweighs handing it to a thread and that the
/// rows it shares with the block below are a small part of it.
inline constexpr int kBlockBoids = 4096;

/// Row boundaries: block b holds rows [rows[b], rows[b+1]); rows.front() = 0, rows.back() = ny.
/// Every block holds at least `min_boids` boids; a grid with fewer in all is one block.
std::vector<int> row_blocks(const NeighbourGrid& g, int min_boids = kBlockBoids);

}  // namespace boidloop
