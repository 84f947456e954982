#include "core/cohere_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_states.hpp"

namespace boidloop {
namespace {

Model cohesion(double alpha = 2.0, double d = 0.2) {
  Params p;
  p.alpha_cohere = alpha;
  p.d_cohere = d;
  return derive(p);
}

Forces grid_forces(const Model& m, const State& s, int threads = 1) {
  NeighbourGrid g;
  g.build(m, s, threads);
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  ForceScratch scratch;
  add_cohere_forces(m, g, scratch, f, threads);
  return f;
}

Forces brute_forces(const Model& m, const State& s) {
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  add_cohere_forces_all_pairs(m, s, f);
  return f;
}

State boids(std::vector<double> x, std::vector<double> y, std::vector<double> vx,
            std::vector<double> vy) {
  State s;
  s.resize(static_cast<int>(x.size()), 5);
  s.x = std::move(x), s.y = std::move(y), s.vx = std::move(vx), s.vy = std::move(vy);
  for (int k = 0; k < 5; ++k) s.nx[k] = 10 + k, s.ny[k] = 10;  // far from every boid
  return s;
}

// A pair: each is pulled towards the other at v0, F = alpha m (v0 c_hat - v).
TEST(CohereForces, APairSteersTowardsEachOther) {
  const Model m = cohesion();
  const double k = m.alpha_cohere * m.m_boid;
  const State s = boids({0.0, 0.1}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0});
  for (const Forces& f : {grid_forces(m, s), brute_forces(m, s)}) {
    EXPECT_DOUBLE_EQ(f.bx[0], k);
    EXPECT_EQ(f.by[0], 0.0);
    EXPECT_DOUBLE_EQ(f.bx[1], -k);
    EXPECT_EQ(f.by[1], 0.0);
  }
}

// A triple: boid 0 at the corner of a right angle steers towards the midpoint of the other two,
// c_0 = (0.05, 0.05), and relaxes its own velocity towards v0 c_hat.
TEST(CohereForces, ABoidSteersTowardsTheMeanPositionOfItsNeighbours) {
  const Model m = cohesion();
  const double k = m.alpha_cohere * m.m_boid, h = 1 / std::sqrt(2.0);
  const State s = boids({0.0, 0.1, 0.0}, {0.0, 0.0, 0.1}, {0.3, 0.0, 0.0}, {0.1, 0.0, 0.0});
  for (const Forces& f : {grid_forces(m, s), brute_forces(m, s)}) {
    EXPECT_NEAR(f.bx[0], k * (h - 0.3), 1e-15);
    EXPECT_NEAR(f.by[0], k * (h - 0.1), 1e-15);
    // Boid 1 sees 0 and 2: c_1 = ((0 + 0)/2 - 0.1, (0 + 0.1)/2) = (-0.1, 0.05).
    const double c = std::hypot(0.1, 0.05);
    EXPECT_NEAR(f.bx[1], k * (-0.1 / c), 1e-15);
    EXPECT_NEAR(f.by[1], k * (0.05 / c), 1e-15);
  }
}

// The cutoff is strict: a neighbour just inside d_cohere pulls with the full strength, one just
// beyond exerts nothing; and a boid with no neighbour feels no cohesion at all (no propulsion
// either, unlike alignment's lone boid).
TEST(CohereForces, ANeighbourJustBeyondDCohereExertsNothing) {
  const Model m = cohesion(2.0, 0.2);
  const double k = m.alpha_cohere * m.m_boid;
  const State inside = boids({0.0, 0.1999999}, {0.0, 0.0}, {0.5, 0.0}, {0.0, 0.0});
  const State beyond = boids({0.0, 0.2000001}, {0.0, 0.0}, {0.5, 0.0}, {0.0, 0.0});
  for (const Forces& f : {grid_forces(m, inside), brute_forces(m, inside)}) {
    EXPECT_DOUBLE_EQ(f.bx[0], k * (1 - 0.5));
    EXPECT_DOUBLE_EQ(f.bx[1], -k);
  }
  for (const Forces& f : {grid_forces(m, beyond), brute_forces(m, beyond)})
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(f.bx[i], 0.0);
      EXPECT_EQ(f.by[i], 0.0);
    }
}

// Neighbours whose mean is the boid's own position (c_i = 0) give no direction and no force.
TEST(CohereForces, NeighboursCentredOnTheBoidExertNothing) {
  const Model m = cohesion();
  const State s = boids({0.0, -0.1, 0.1}, {0.0, 0.0, 0.0}, {0.7, 0.0, 0.0}, {0.2, 0.0, 0.0});
  for (const Forces& f : {grid_forces(m, s), brute_forces(m, s)}) {
    EXPECT_EQ(f.bx[0], 0.0);
    EXPECT_EQ(f.by[0], 0.0);
    EXPECT_NE(f.bx[1], 0.0);  // the outer two do see a mean off themselves
  }
}

// alpha_cohere = 0 (the default) adds nothing, whatever the neighbours.
TEST(CohereForces, OffAddsNothing) {
  const Model m = derive(Params{});
  const State s = testing::random_state(500, 150, 5);
  const Forces a = grid_forces(m, s), b = brute_forces(m, s);
  for (int i = 0; i < 500; ++i) {
    EXPECT_EQ(a.bx[i], 0.0);
    EXPECT_EQ(b.by[i], 0.0);
  }
}

// Through the grid as over all pairs, for d_cohere below, at and above the other cutoffs (above
// them the grid grows to reach it); one thread or two, the same bits.
TEST(CohereForces, GridEqualsAllPairsAndThreadsGiveTheSameBits) {
  for (double d : {0.03, 0.2, 0.5}) {
    const Model m = cohesion(3.0, d);
    const State s = testing::random_state(d > 0.3 ? 2000 : 9000, 150, 17, 0.01, 1.5, -0.5);
    const Forces a = grid_forces(m, s, 1), two = grid_forces(m, s, 2), b = brute_forces(m, s);
    int differ = 0, pulled = 0;
    for (int i = 0; i < s.n_boids(); ++i) {
      differ += a.bx[i] != two.bx[i] || a.by[i] != two.by[i];
      pulled += a.bx[i] != 0 || a.by[i] != 0;
      EXPECT_NEAR(a.bx[i], b.bx[i], 1e-12) << "d_cohere " << d << " boid " << i;
      EXPECT_NEAR(a.by[i], b.by[i], 1e-12) << "d_cohere " << d << " boid " << i;
    }
    EXPECT_EQ(differ, 0) << "d_cohere " << d;
    EXPECT_GT(pulled, s.n_boids() / 2) << "d_cohere " << d;
  }
}

}  // namespace
}  // namespace boidloop
