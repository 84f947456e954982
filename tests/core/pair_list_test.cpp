#include "core/pair_list.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "test_states.hpp"

namespace boidloop {
namespace {

NeighbourGrid grid_of(const State& s) {
  NeighbourGrid g;
  g.build(derive(Params{}), s);
  return g;
}

TEST(PairList, EveryPairWithinTheCutoffOnceInCellOrder) {
  const State s = testing::random_state(500, 150, 21);
  const NeighbourGrid g = grid_of(s);
  const double cut = derive(Params{}).cut_boid(), cut2 = cut * cut;
  PairList pairs;
  find_boid_pairs(g, cut2, pairs);
  int expected = 0;
  for (int i = 0; i < g.n_boids(); ++i)
    for (int j = i + 1; j < g.n_boids(); ++j) {
      const double dx = g.bx[i] - g.bx[j], dy = g.by[i] - g.by[j];
      expected += dx * dx + dy * dy < cut2;
    }
  EXPECT_EQ(pairs.size(), expected);
  for (int l = 0; l + 1 < static_cast<int>(pairs.first.size()); ++l)
    for (int p = pairs.first[l]; p < pairs.first[l + 1]; ++p) {
      const int i = pairs.a0 + l, j = pairs.b[p];
      EXPECT_LT(i, j);  // each pair once, from its first boid in cell order
      const double dx = g.bx[i] - g.bx[j], dy = g.by[i] - g.by[j];
      EXPECT_EQ(pairs.r2[p], dx * dx + dy * dy);
    }
}

// The pairs that a block finds again from its side are those that the search of the rows below
// found with a partner in the block: the same pairs, r^2 bit for bit, grouped by the partner and
// in the order in which the search below listed them for it.
TEST(PairList, FromBelowMirrorsThePairsThatCrossIntoABlock) {
  const State s = testing::random_state(500, 150, 21);
  const NeighbourGrid g = grid_of(s);
  const double cut = derive(Params{}).cut_boid(), cut2 = cut * cut;
  const int row_lo = g.geometry.ny / 2, j0 = g.boids.start[row_lo * g.geometry.nx];
  PairList below, from_below;
  find_boid_pairs(g, cut2, 0, row_lo, below);
  find_boid_pairs_from_below(g, cut2, row_lo, g.geometry.ny, from_below);
  std::vector<std::vector<std::pair<int, double>>> expected(g.n_boids() - j0);
  int crossing = 0;
  for (int l = 0; l + 1 < static_cast<int>(below.first.size()); ++l)
    for (int p = below.first[l]; p < below.first[l + 1]; ++p)
      if (below.b[p] >= j0)
        expected[below.b[p] - j0].emplace_back(below.a0 + l, below.r2[p]), ++crossing;
  ASSERT_GT(crossing, 20);
  EXPECT_EQ(from_below.a0, j0);
  EXPECT_EQ(from_below.size(), crossing);
  for (int l = 0; l < static_cast<int>(expected.size()); ++l) {
    std::vector<std::pair<int, double>> found;
    if (l + 1 < static_cast<int>(from_below.first.size()))
      for (int p = from_below.first[l]; p < from_below.first[l + 1]; ++p)
        found.emplace_back(from_below.b[p], from_below.r2[p]);
    EXPECT_EQ(found, expected[l]) << "boid " << j0 + l;
  }
}

}  // namespace
}  // namespace boidloop
