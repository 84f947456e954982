#include "core/pair_list.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace boidloop
