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
  for (const BlockCut cut : {BlockCut{400, 1}, BlockCut{1, 4}, BlockCut{400, 3}}) {
    const std::vector<int> rows = row_blocks(g, cut);
    // 3000 boids over 21 rows, in blocks of >= 400 boids, or of >= 8 or 6 rows: several blocks
    ASSERT_GE(rows.size(), 3u) << cut.boids << ", " << cut.rows_per_reach;
    EXPECT_EQ(rows.front(), 0);
    EXPECT_EQ(rows.back(), g.geometry.ny);
    for (std::size_t b = 0; b + 1 < rows.size(); ++b) {
      EXPECT_GE(rows[b + 1] - rows[b], cut.rows_per_reach * g.geometry.reach) << "block " << b;
      EXPECT_GE(boids_in(g, rows[b], rows[b + 1]), cut.boids) << "block " << b;
    }
  }
}

TEST(RowBlocks, FewerBoidsOrRowsThanTheMinimumMakeOneBlock) {
  const NeighbourGrid g = grid_of(300);
  EXPECT_EQ(row_blocks(g, {400, 1}), (std::vector<int>{0, g.geometry.ny}));
  EXPECT_EQ(row_blocks(g), (std::vector<int>{0, g.geometry.ny}));
  const NeighbourGrid many = grid_of(3000);
  const int reaches = many.geometry.ny / many.geometry.reach;
  EXPECT_EQ(row_blocks(many, {1, reaches / 2 + 1}), (std::vector<int>{0, many.geometry.ny}));
}

}  // namespace
}  // namespace boidloop
