#include "core/row_blocks.hpp"

namespace boidloop {

std::vector<int> row_blocks(const NeighbourGrid& g, BlockCut cut) {
  const GridGeometry& geo = g.geometry;
  const int* start = g.boids.start.data();
  const int total = start[geo.ny * geo.nx];
  const int min_rows = cut.rows_per_reach * geo.reach;
  std::vector<int> rows{0};
  for (int row = 1; row < geo.ny; ++row) {
    const int in_block = start[row * geo.nx] - start[rows.back() * geo.nx];
    const int left = total - start[row * geo.nx];
    // Cut when this block is full and enough is left for another.
    if (in_block >= cut.boids && left >= cut.boids && row - rows.back() >= min_rows &&
        geo.ny - row >= min_rows)
      rows.push_back(row);
  }
  rows.push_back(geo.ny);
  return rows;
}

}  // namespace boidloop
