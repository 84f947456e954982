#include "core/row_blocks.hpp"

namespace boidloop {

std::vector<int> row_blocks(const NeighbourGrid& g, int min_boids) {
  const GridGeometry& geo = g.geometry;
  const int* start = g.boids.start.data();
  const int total = start[geo.ny * geo.nx];
  std::vector<int> rows{0};
  for (int row = 1; row < geo.ny; ++row) {
    const int in_block = start[row * geo.nx] - start[rows.back() * geo.nx];
    const int left = total - start[row * geo.nx];
    // Cut when this block is full and enough is left for another.
    if (in_block >= min_boids && left >= min_boids) rows.push_back(row);
  }
  rows.push_back(geo.ny);
  return rows;
}

}  // namespace boidloop
