#include "core/cell_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_states.hpp"

namespace boidloop {
namespace {

TEST(CellGrid, EveryParticleOnceInItsCellInIndexOrder) {
  const State s = testing::random_state(500, 150, 3, 0.01, 5.0, -2.0);
  const GridGeometry g = make_geometry(s, 0.2, 10000);
  CellList cl;
  cl.build(g, s.x, s.y);
  ASSERT_EQ(cl.start.back(), 500);
  std::vector<int> seen(500, 0);
  for (int c = 0; c < g.n_cells(); ++c)
    for (int k = cl.start[c]; k < cl.start[c + 1]; ++k) {
      const int i = cl.index[k];
      ++seen[i];
      EXPECT_EQ(g.cy(s.y[i]) * g.nx + g.cx(s.x[i]), c);
      if (k > cl.start[c]) {
        EXPECT_LT(cl.index[k - 1], i);  // stable
      }
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(CellGrid, SortedByCellIsTheOrderOfTheCellList) {
  const State s = testing::random_state(500, 150, 3, 0.01, 5.0, -2.0);
  const GridGeometry g = make_geometry(s, 0.05, 10000);
  CellList cl;
  cl.build(g, s.x, s.y);
  SortedByCell sorted;
  sorted.build(g, s.x, s.y);
  EXPECT_EQ(sorted.index, cl.index);
  for (int k = 0; k < 500; ++k) {
    const int i = sorted.index[k];
    EXPECT_EQ(sorted.cell[k], g.cy(s.y[i]) * g.nx + g.cx(s.x[i]));
  }
}

// A rebuild starts from the last order: after a small move (a few particles change cells: the
// insertion sort) and after a new state altogether (the full sort), the order is the CellList's.
TEST(CellGrid, SortedByCellRebuiltAfterAMoveIsTheOrderOfTheCellList) {
  State s = testing::random_state(500, 150, 3, 0.01, 5.0, -2.0);
  const GridGeometry g = make_geometry(s, 0.05, 10000);
  SortedByCell sorted;
  sorted.build(g, s.x, s.y);
  for (int i = 0; i < 500; i += 25) s.x[i] += 0.03;  // some cross into the next cell
  for (const State& t : {s, testing::random_state(500, 150, 4, 0.01, 5.0, -2.0)}) {
    CellList cl;
    cl.build(g, t.x, t.y);
    sorted.build(g, t.x, t.y);
    EXPECT_EQ(sorted.index, cl.index);
  }
}

TEST(CellGrid, GeometryCoversTheExtentWithCellsNoSmallerThanTheCutoff) {
  const State s = testing::random_state(100, 50, 4, 0.01, -30.0, 12.0);
  const GridGeometry g = make_geometry(s, 0.2, 10000);
  EXPECT_GE(g.cell, 0.2);
  EXPECT_LE(g.x0, -31.0 + 0.02);
  EXPECT_GE(g.x0 + g.nx * g.cell, -29.0 - 0.02);
  EXPECT_GE(g.y0 + g.ny * g.cell, 13.0 - 0.02);
}

TEST(CellGrid, CellCountIsCappedByGrowingCells) {
  State s = testing::random_state(10, 10, 5);
  s.x[0] = 1000.0;  // one far-away boid
  const GridGeometry g = make_geometry(s, 0.01, 100);
  EXPECT_LE(g.n_cells(), 100);
  EXPECT_GE(g.cell, 0.01);
}

TEST(CellGrid, ACutoffSpanningTheLoopGivesATinyGrid) {
  const State s = testing::random_state(100, 50, 6);
  const GridGeometry g = make_geometry(s, 3.3, 10000);
  EXPECT_LE(g.nx, 1);
  EXPECT_LE(g.ny, 1);
}

TEST(CellGrid, NeighbourGridCopiesBoidsInCellOrder) {
  const State s = testing::random_state(200, 100, 7);
  Model m = derive(Params{});
  NeighbourGrid ng;
  ng.build(m, s);
  for (int k = 0; k < 200; ++k) {
    const int i = ng.boids.index[k];
    EXPECT_EQ(ng.bx[k], s.x[i]);
    EXPECT_EQ(ng.by[k], s.y[i]);
    EXPECT_EQ(ng.bp[k][0], s.x[i]);
    EXPECT_EQ(ng.bp[k][1], s.y[i]);
    EXPECT_EQ(ng.bv[k][0], s.vx[i]);
    EXPECT_EQ(ng.bv[k][1], s.vy[i]);
  }
  for (int k = 0; k < 100; ++k) EXPECT_EQ(ng.ny[k], s.ny[ng.nodes.index[k]]);
  // The fine grid orders the nodes at the node-boid cutoff, the coarse one the boid-boid cutoffs.
  EXPECT_GE(ng.fine.cell * ng.fine.reach, m.cut_interact());
  EXPECT_GE(ng.geometry.cell * ng.geometry.reach, m.cut_boid());
  EXPECT_LT(ng.fine.cell * ng.fine.reach, ng.geometry.cell * ng.geometry.reach);
}

// Boids stored in another order but carrying their ids give the grid of the original order.
TEST(CellGrid, IdsOrderTheBoidsWithinACellWhereverTheyAreStored) {
  // 300 boids are binned in the order of their ids, more than kSortByIdMax in the order in which
  // they are stored and then sorted within each cell: both must give the grid of the ids.
  for (const int n : {300, kSortByIdMax + 3000}) {
    SCOPED_TRACE(n);
    const State s = testing::random_state(n, 100, 8);
    const Model m = derive(Params{});
    State t = s;
    std::vector<int> id(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      id[k] = static_cast<int>((k * 7LL + 3) % n);  // a permutation: n is not a multiple of 7
      t.x[k] = s.x[id[k]], t.y[k] = s.y[id[k]], t.vx[k] = s.vx[id[k]], t.vy[k] = s.vy[id[k]];
    }
    NeighbourGrid a, b;
    a.build(m, s);
    b.build(m, t, 2, id.data());
    EXPECT_EQ(b.ids, a.boids.index);
    EXPECT_EQ(b.ids, a.ids);
    EXPECT_EQ(b.bx, a.bx);
    EXPECT_EQ(b.by, a.by);
    for (int k = 0; k < n; ++k) ASSERT_EQ(id[b.boids.index[k]], b.ids[k]);
  }
}

}  // namespace
}  // namespace boidloop
