#include "core/boid_forces.hpp"

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "core/force_laws.hpp"
#include "force_test_support.hpp"
#include "test_states.hpp"

namespace boidloop {
namespace {

Forces grid_forces(const Model& m, const State& s, int threads = 1, BlockCut cut = {}) {
  NeighbourGrid g;
  g.build(m, s);
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  ForceScratch scratch;
  add_boid_forces(m, g, scratch, f, threads, cut);
  return f;
}

Forces brute_forces(const Model& m, const State& s) {
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  add_boid_forces_all_pairs(m, s, f);
  return f;
}

TEST(BoidForces, RepelIsMinusTheGradientOfItsPotential) {
  Model m = derive(Params{});
  m.alpha_align = 0;  // repel alone
  const State s = testing::random_state(400, 150, 11);
  const Forces f = grid_forces(m, s);
  auto energy = [&](const State& t) { return repel_energy(m, t); };
  int checked = 0;
  for (int i = 0; i < 400; i += 13) {
    const double gx = testing::minus_gradient(energy, s, &State::x, i);
    const double gy = testing::minus_gradient(energy, s, &State::y, i);
    if (std::hypot(f.bx[i], f.by[i]) < 1e-6) continue;  // no neighbour within 2 d_repel
    EXPECT_LE(testing::vector_rel(gx, gy, f.bx[i], f.by[i]), 1e-6) << "boid " << i;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

Model with_precision(const Params& base, PairPrecision precision) {
  Params p = base;
  p.pair_precision = precision;
  return derive(p);
}

constexpr PairPrecision kPrecisions[] = {PairPrecision::double_precision, PairPrecision::mixed};

// The two shares of a pair are one k times opposite separations (in either precision): momentum
// is kept but for the round-off of the double sums.
TEST(BoidForces, RepelConservesMomentum) {
  for (const PairPrecision precision : kPrecisions) {
    Params p;
    p.alpha_align = 0;
    const Model m = with_precision(p, precision);
    const State s = testing::random_state(400, 150, 12);
    const Forces f = grid_forces(m, s);
    double sx = 0, sy = 0, scale = 0;
    for (int i = 0; i < 400; ++i)
      sx += f.bx[i], sy += f.by[i], scale += std::hypot(f.bx[i], f.by[i]);
    EXPECT_LT(std::hypot(sx, sy), 1e-14 * scale) << to_string(precision);
  }
}

TEST(BoidForces, GridEqualsAllPairs) {
  for (double d_align : {0.2, 0.01, 1.1, 3.3}) {
    Params p;
    p.d_align = d_align;
    p.d_repel = d_align > 1 ? 0.4 : 0.1;
    const Model m = derive(p);
    const State s = testing::random_state(300, 150, 13, 0.01, 2.5, -7.0);
    const Forces a = grid_forces(m, s), b = brute_forces(m, s);
    for (int i = 0; i < 300; ++i) {
      EXPECT_NEAR(a.bx[i], b.bx[i], 1e-13) << "d_align " << d_align << " boid " << i;
      EXPECT_NEAR(a.by[i], b.by[i], 1e-13) << "d_align " << d_align << " boid " << i;
    }
  }
}

// Above kChunkBoids (2048) a block lists its pairs a few rows at a time, and blocks of rows find
// the pairs across their cuts from both sides: every pair is still counted once.
TEST(BoidForces, GridEqualsAllPairsInChunksAndBlocks) {
  const Model m = derive(Params{});
  const State s = testing::random_state(5000, 150, 16);
  const Forces b = brute_forces(m, s);
  for (const BlockCut cut : {BlockCut{}, BlockCut{1024, 1}}) {
    const Forces a = grid_forces(m, s, 2, cut);
    int differ = 0;
    for (int i = 0; i < 5000; ++i)
      differ += std::hypot(a.bx[i] - b.bx[i], a.by[i] - b.by[i]) > 1e-12;
    EXPECT_EQ(differ, 0) << "blocks of " << cut.boids << " boids";
  }
}

// Blocks of rows change who finds a pair, never the order in which a boid adds its shares: one
// block, many small ones, one thread or two all give the same bits, for each of the kernels
// (every pair repels and aligns; some only repel; some only align), in either precision.
TEST(BoidForces, BlocksAndThreadsGiveTheSameBits) {
  for (const PairPrecision precision : kPrecisions)
    for (double d_align : {0.2, 0.01, 1.1}) {
      Params p;
      p.d_align = d_align;
      p.d_repel = d_align > 1 ? 0.4 : 0.1;
      const Model m = with_precision(p, precision);
      const State s = testing::random_state(3000, 150, 14);
      const Forces one = grid_forces(m, s, 1, {1 << 30});
      struct Cut {
        int threads;
        BlockCut blocks;
      };
      // Blocks of one reach of rows (two of the ~21 rows here) share all their rows with the
      // blocks about them.
      for (const Cut c : {Cut{1, {64, 1}}, Cut{2, {64, 1}}, Cut{2, {700, 1}}, Cut{2, {64, 3}},
                          Cut{2, {1 << 30}}}) {
        const Forces f = grid_forces(m, s, c.threads, c.blocks);
        int differ = 0;
        for (int i = 0; i < 3000; ++i) differ += f.bx[i] != one.bx[i] || f.by[i] != one.by[i];
        EXPECT_EQ(differ, 0) << to_string(precision) << ", d_align " << d_align << ", " << c.threads
                             << " threads, blocks of " << c.blocks.boids << " boids and "
                             << c.blocks.rows_per_reach << " reaches of rows";
      }
    }
}

// pair_precision = mixed evaluates Eq. (4) in single precision from the double r^2: the same
// pairs, each force within single-precision round-off, so every total within a few single ulps
// of the largest pair force; and not the double bits. For each kernel (every pair repels and
// aligns; some only repel; some only align).
TEST(BoidForces, MixedPrecisionAgreesWithDoubleToSinglePrecision) {
  for (double d_align : {0.2, 0.01, 1.1}) {
    Params p;
    p.d_align = d_align;
    p.d_repel = d_align > 1 ? 0.4 : 0.1;
    const Model exact = with_precision(p, PairPrecision::double_precision);
    const Model mixed = with_precision(p, PairPrecision::mixed);
    const State s = testing::random_state(1000, 150, 31, 0.01, 2.5, -7.0);
    const Forces a = grid_forces(mixed, s), b = grid_forces(exact, s);
    const double scale = exact.m_boid * exact.u_repel / exact.d_repel;  // a pair's force at r = 0
    double worst = 0;
    for (int i = 0; i < 1000; ++i)
      worst = std::max(worst, std::hypot(a.bx[i] - b.bx[i], a.by[i] - b.by[i]) / scale);
    // A boid has about 10 repelling neighbours at d_repel = 0.1 and 200 at 0.4 here.
    EXPECT_LT(worst, p.d_repel > 0.1 ? 1e-5 : 1e-6) << "d_align " << d_align;
    EXPECT_GT(worst, 0) << "d_align " << d_align << ": the double bits in single precision?";
  }
}

TEST(BoidForces, AlignSteersTowardTheNeighboursMeanVelocityAtSpeedV0) {
  Model m = derive(Params{});
  m.u_repel = 0;
  State s;
  s.resize(3, 5);
  s.x = {0.0, 0.1, 0.15};
  s.y = {0.0, 0.0, 0.0};
  s.vx = {0.5, 0.0, 2.0};
  s.vy = {0.0, 1.0, 0.0};
  const Forces f = brute_forces(m, s);
  // Boid 0: w = v1 + v2 = (2, 1); F = alpha m (w_hat - v).
  const double c = m.alpha_align * m.m_boid, w = std::sqrt(5.0);
  EXPECT_NEAR(f.bx[0], c * (2 / w - 0.5), 1e-15);
  EXPECT_NEAR(f.by[0], c * (1 / w), 1e-15);
  // A lone boid (here: beyond d_align of all) propels along its own velocity.
  s.x[0] = -0.5;
  const Forces g = brute_forces(m, s);
  EXPECT_NEAR(g.bx[0], c * (1 - 0.5), 1e-15);
  EXPECT_EQ(g.by[0], 0.0);
}

TEST(BoidForces, CoincidentBoidsExertNothingAndAZeroSumSteersToZero) {
  Model m = derive(Params{});
  State s;
  s.resize(3, 5);
  s.x = {0.0, 0.0, 0.05};
  s.y = {0.0, 0.0, 0.0};
  s.vx = {1.0, -1.0, 1.0};  // boid 1 coincides with boid 0, and w_2 = v_0 + v_1 = 0
  s.vy = {0.0, 0.0, 0.0};
  const Forces f = brute_forces(m, s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(f.bx[i]));
    EXPECT_TRUE(std::isfinite(f.by[i]));
  }
  // Boid 2 sees w = 0, so w_hat = 0 and only -alpha m v plus the repulsion from 0 and 1 remain.
  const double repel = 2 * RepelLaw(m).over_r(0.05) * 0.05;
  EXPECT_NEAR(f.bx[2], -m.alpha_align * m.m_boid * 1.0 + repel, 1e-15);
}

Model with_align_mode(Params p, AlignMode mode) {
  p.align_mode = mode;
  return derive(p);
}

// Nematic alignment only changes the sign of pairs moving against each other: where every pair
// has v_i . v_j > 0 (all velocities inside one quadrant) the two modes give the same bits, for
// each of the kernels (every pair aligns; some only repel; some only align) and both precisions.
TEST(BoidForces, NematicAndPolarAgreeWhenNoPairMovesAgainstTheOther) {
  for (const PairPrecision precision : kPrecisions)
    for (double d_align : {0.2, 0.01, 1.1}) {
      Params p;
      p.d_align = d_align;
      p.d_repel = d_align > 1 ? 0.4 : 0.1;
      p.pair_precision = precision;
      State s = testing::random_state(2000, 150, 21);
      for (int i = 0; i < 2000; ++i) s.vx[i] = std::fabs(s.vx[i]), s.vy[i] = std::fabs(s.vy[i]);
      const Forces polar = grid_forces(with_align_mode(p, AlignMode::polar), s, 2, {256, 1});
      const Forces nematic = grid_forces(with_align_mode(p, AlignMode::nematic), s, 2, {256, 1});
      int differ = 0;
      for (int i = 0; i < 2000; ++i)
        differ += polar.bx[i] != nematic.bx[i] || polar.by[i] != nematic.by[i];
      EXPECT_EQ(differ, 0) << "d_align " << d_align;
    }
}

// Eq. (7) in nematic mode on a constructed triple: w_i = sum_j s_ij v_j, s_ij = -1 where
// v_i . v_j < 0. Boid 0 (1, 0) meets boid 1 (-1, 0) head on and boid 2 (0.5, 0.5) at 45 degrees.
TEST(BoidForces, NematicAlignmentCountsAnAntiparallelNeighbourWithMinusItsVelocity) {
  Params p;
  p.u_repel = 0;
  State s;
  s.resize(3, 5);
  s.x = {0.0, 0.1, 0.05};
  s.y = {0.0, 0.0, 0.05};
  s.vx = {1.0, -1.0, 0.5};
  s.vy = {0.0, 0.0, 0.5};
  const Model polar = with_align_mode(p, AlignMode::polar);
  const Model nematic = with_align_mode(p, AlignMode::nematic);
  const double c = polar.alpha_align * polar.m_boid;
  // The force of Eqs. (5)-(6) for w = (wx, wy) on boid i.
  const auto expected = [&](int i, double wx, double wy) {
    const double w = std::hypot(wx, wy);
    return std::pair{c * (wx / w - s.vx[i]), c * (wy / w - s.vy[i])};
  };
  struct Case {
    int i;
    double polar_wx, polar_wy, nematic_wx, nematic_wy;
  };
  // Boid 0: polar v1 + v2 = (-0.5, 0.5); nematic -v1 + v2 = (1.5, 0.5).
  // Boid 1: polar v0 + v2 = (1.5, 0.5); nematic -v0 - v2 = (-1.5, -0.5) (both against it).
  // Boid 2: v2 . v0 > 0, v2 . v1 < 0: polar (0, 0) (w_hat = 0); nematic v0 - v1 = (2, 0).
  for (const Case k : {Case{0, -0.5, 0.5, 1.5, 0.5}, Case{1, 1.5, 0.5, -1.5, -0.5}}) {
    for (const Forces& f : {brute_forces(polar, s), grid_forces(polar, s)}) {
      const auto [ex, ey] = expected(k.i, k.polar_wx, k.polar_wy);
      EXPECT_NEAR(f.bx[k.i], ex, 1e-15) << "polar, boid " << k.i;
      EXPECT_NEAR(f.by[k.i], ey, 1e-15) << "polar, boid " << k.i;
    }
    for (const Forces& f : {brute_forces(nematic, s), grid_forces(nematic, s)}) {
      const auto [ex, ey] = expected(k.i, k.nematic_wx, k.nematic_wy);
      EXPECT_NEAR(f.bx[k.i], ex, 1e-15) << "nematic, boid " << k.i;
      EXPECT_NEAR(f.by[k.i], ey, 1e-15) << "nematic, boid " << k.i;
    }
  }
  for (const Forces& f : {brute_forces(nematic, s), grid_forces(nematic, s)}) {
    const auto [ex, ey] = expected(2, 2.0, 0.0);
    EXPECT_NEAR(f.bx[2], ex, 1e-15);
    EXPECT_NEAR(f.by[2], ey, 1e-15);
  }
  const Forces f = grid_forces(polar, s);
  EXPECT_NEAR(f.bx[2], -c * 0.5, 1e-15);  // w = 0: only -alpha m v
  EXPECT_NEAR(f.by[2], -c * 0.5, 1e-15);
}

// Nematic mode through the grid equals the all-pairs reference at random velocities, and gives
// the same bits for any blocks and threads, for each kernel.
TEST(BoidForces, NematicGridEqualsAllPairsAndBlocksAndThreadsGiveTheSameBits) {
  for (double d_align : {0.2, 0.01, 1.1}) {
    Params p;
    p.d_align = d_align;
    p.d_repel = d_align > 1 ? 0.4 : 0.1;
    const Model m = with_align_mode(p, AlignMode::nematic);
    const State s = testing::random_state(3000, 150, 23);
    const Forces one = grid_forces(m, s, 1, {1 << 30}), b = brute_forces(m, s);
    const Forces blocks = grid_forces(m, s, 2, {64, 1});
    int differ = 0;
    for (int i = 0; i < 3000; ++i) {
      differ += blocks.bx[i] != one.bx[i] || blocks.by[i] != one.by[i];
      EXPECT_NEAR(one.bx[i], b.bx[i], 1e-12) << "d_align " << d_align << " boid " << i;
      EXPECT_NEAR(one.by[i], b.by[i], 1e-12) << "d_align " << d_align << " boid " << i;
    }
    EXPECT_EQ(differ, 0) << "d_align " << d_align;
  }
}

}  // namespace
}  // namespace boidloop
