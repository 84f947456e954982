#include "core/initial.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

double mean_tangential(const State& s) {
  double t = 0;
  for (int i = 0; i < s.n_boids(); ++i)
    t += (s.x[i] * s.vy[i] - s.y[i] * s.vx[i]) / std::hypot(s.x[i], s.y[i]);
  return t / s.n_boids();
}

TEST(Initial, BoidsFillTheDiscOfRadiusPointNineUniformly) {
  Params p;
  p.n_boids = 20000;
  const State s = initial_state(p);
  int inner_half = 0;
  for (int i = 0; i < p.n_boids; ++i) {
    const double r = std::hypot(s.x[i], s.y[i]);
    ASSERT_LT(r, 0.9);
    if (r < 0.9 / std::sqrt(2.0)) ++inner_half;  // half of the area
  }
  EXPECT_NEAR(inner_half / 20000.0, 0.5, 0.015);
}

TEST(Initial, AnnulusOption) {
  Params p;
  p.inner_radius = 0.5;
  const State s = initial_state(p);
  for (int i = 0; i < p.n_boids; ++i) {
    const double r = std::hypot(s.x[i], s.y[i]);
    EXPECT_GE(r, 0.5 - 1e-12);
    EXPECT_LT(r, 0.9);
  }
}

TEST(Initial, RotatingStartCirculatesAtPointEightStillStartDoesNot) {
  Params p;
  p.n_boids = 4000;
  State s = initial_state(p);
  EXPECT_NEAR(mean_tangential(s), 0.8, 0.01);
  p.start = Start::still;
  s = initial_state(p);
  EXPECT_NEAR(mean_tangential(s), 0.0, 0.01);
  for (int i = 0; i < p.n_boids; ++i) EXPECT_NEAR(std::hypot(s.vx[i], s.vy[i]), 0.1, 1e-15);
}

TEST(Initial, NodesEquallySpacedOnTheUnitCircleAtRest) {
  const Params p;
  const State s = initial_state(p);
  ASSERT_EQ(s.n_nodes(), 150);
  for (int k = 0; k < 150; ++k) {
    EXPECT_NEAR(std::hypot(s.nx[k], s.ny[k]), 1.0, 1e-15);
    EXPECT_EQ(s.ux[k], 0.0);
    EXPECT_EQ(s.uy[k], 0.0);
    const int j = (k + 1) % 150;
    EXPECT_NEAR(std::hypot(s.nx[j] - s.nx[k], s.ny[j] - s.ny[k]), 2 * std::sin(M_PI / 150), 1e-14);
  }
  // Counter-clockwise order, node 0 on the +x axis.
  EXPECT_EQ(s.nx[0], 1.0);
  EXPECT_GT(s.ny[1], 0.0);
}

TEST(Initial, SameSeedSameBitsOtherSeedOtherStart) {
  Params p;
  EXPECT_EQ(hash(initial_state(p)), hash(initial_state(p)));
  Params q = p;
  q.seed = 2;
  EXPECT_NE(hash(initial_state(p)), hash(initial_state(q)));
  // Boid i's draws do not depend on how many boids there are.
  Params r = p;
  r.n_boids = 10;
  const State a = initial_state(p), b = initial_state(r);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.x[i], b.x[i]);
}

}  // namespace
}  // namespace boidloop
