#include "core/row_blocks.hpp"

#include <gtest/gtest.h>

#include "test_states.hpp"

namespace boidloop {
namespace {

NeighbourGrid grid_of(int n_boids) {
  NeighbourGrid g;
  g.build(derive(Params{}), testing::random_state(n_boids, 150, 21));
  return g;
}

int boids_in(const NeighbourGrid& g, int row_lo, int row_hi) {
  const int nx = g.geometry.nx;
  return g.boids.start[row_hi * nx] - g.boids.start[row_lo * nx];
}

TEST(RowBlocks, CoverEveryRowInOrderWithAtLeastTheMinimumEach) {
  const NeighbourGrid g = grid_of(3000);
  const std::vector<int> rows = row_blocks(g, 400);
  ASSERT_GE(rows.size(), 4u);  // 3000 boids in blocks of >= 400: several blocks
  EXPECT_EQ(rows.front(), 0);
  EXPECT_EQ(rows.back(), g.geometry.ny);
  for (std::size_t b = 0; b + 1 < rows.size(); ++b) {
    EXPECT_LT(rows[b], rows[b + 1]);
    EXPECT_GE(boids_in(g, rows[b], rows[b + 1]), 400) << "block " << b;
  }
}

TEST(RowBlocks, FewerBoidsThanTheMinimumMakeOneBlock) {
  const NeighbourGrid g = grid_of(300);
  EXPECT_EQ(row_blocks(g, 400), (std::vector<int>{0, g.geometry.ny}));
  EXPECT_EQ(row_blocks(g), (std::vector<int>{0, g.geometry.ny}));
}

}  // namespace
}  // namespace boidloop
