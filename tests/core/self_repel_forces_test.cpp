#include "core/self_repel_forces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/energy.hpp"
#include "core/initial.hpp"
#include "core/rng.hpp"
#include "core/simulation.hpp"
#include "force_test_support.hpp"

namespace boidloop {
namespace {

Model self_repel_model(double d = 0.03, double f = 1.5, int n_nodes = 150) {
  Params p;
  p.n_nodes = n_nodes;
  p.d_self_repel = d;
  p.f_self_repel = f;
  return derive(p);
}

// A loop flattened to a band of half-width 0.03 with random jitter, so that the two walls, and the
// nodes where it turns, are within 3 d_self_repel of many others.
State flattened_loop(std::uint64_t seed, int n_nodes = 150) {
  State s;
  s.resize(0, n_nodes);
  for (int k = 0; k < n_nodes; ++k) {
    const double th = 2 * std::numbers::pi * k / n_nodes;
    s.nx[k] = 1.2 * std::cos(th) + 0.01 * (2 * rng::uniform(seed, k, 0) - 1);
    s.ny[k] = 0.03 * std::sin(th) + 0.01 * (2 * rng::uniform(seed, k, 1) - 1);
  }
  return s;
}

Forces via_grid(const Model& m, const State& s) {
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  CellList cells;
  add_self_repel_forces(m, s, cells, f);
  return f;
}

TEST(SelfRepelForces, AreMinusTheGradientOfTheirPotential) {
  const Model m = self_repel_model();
  const State s = flattened_loop(41);
  const Forces f = via_grid(m, s);
  auto energy = [&](const State& t) { return self_repel_energy(m, t); };
  int checked = 0;
  for (int k = 0; k < s.n_nodes(); k += 3)
    checked += testing::expect_minus_gradient(energy, s, &State::nx, &State::ny, k, f.nx[k],
                                              f.ny[k], "node");
  EXPECT_GT(checked, 30);
}

TEST(SelfRepelForces, AreEqualAndOpposite) {
  const Forces f = via_grid(self_repel_model(), flattened_loop(42));
  double sx = 0, sy = 0, scale = 0;
  for (std::size_t k = 0; k < f.nx.size(); ++k)
    sx += f.nx[k], sy += f.ny[k], scale += std::hypot(f.nx[k], f.ny[k]);
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(std::hypot(sx, sy), 1e-13 * scale);
}

TEST(SelfRepelForces, GridEqualsAllPairs) {
  // d = 0.03 gives many cells; d = 1 puts the whole band in a few, where the search is all-pairs.
  for (const double d : {0.03, 0.01, 1.0}) {
    const Model m = self_repel_model(d);
    const State s = flattened_loop(43);
    const Forces a = via_grid(m, s);
    Forces b;
    b.reset(0, s.n_nodes());
    add_self_repel_forces_all_pairs(m, s, b);
    for (int k = 0; k < s.n_nodes(); ++k) {
      EXPECT_NEAR(a.nx[k], b.nx[k], 1e-12 * (1 + std::fabs(b.nx[k]))) << "d " << d << " node " << k;
      EXPECT_NEAR(a.ny[k], b.ny[k], 1e-12 * (1 + std::fabs(b.ny[k]))) << "d " << d << " node " << k;
    }
  }
}

TEST(SelfRepelForces, NeighboursCloserThanThreeAlongTheLoopAreExcluded) {
  // Ten nodes on a circle of radius 0.001: every pair is within the cutoff 0.09, so node 0 feels
  // exactly the nodes 3 to 7 (both ways round), each with the law of Eq. (20).
  const Model m = self_repel_model(0.03, 1.5, 10);
  State s;
  s.resize(0, 10);
  for (int k = 0; k < 10; ++k) {
    const double th = 2 * std::numbers::pi * k / 10;
    s.nx[k] = 1e-3 * std::cos(th), s.ny[k] = 1e-3 * std::sin(th);
  }
  const Forces f = via_grid(m, s);
  double ex = 0, ey = 0;
  for (int j = 3; j <= 7; ++j) {
    const double dx = s.nx[0] - s.nx[j], dy = s.ny[0] - s.ny[j], r = std::hypot(dx, dy);
    ex += m.f_self_repel * std::exp(-r / m.d_self_repel) * dx / r;
    ey += m.f_self_repel * std::exp(-r / m.d_self_repel) * dy / r;
  }
  EXPECT_NEAR(f.nx[0], ex, 1e-12 * std::hypot(ex, ey));
  EXPECT_NEAR(f.ny[0], ey, 1e-12 * std::hypot(ex, ey) + 1e-15);
  EXPECT_EQ(loop_separation(0, 7, 10), 3);
  EXPECT_EQ(loop_separation(0, 8, 10), 2);
  EXPECT_EQ(loop_separation(9, 1, 10), 2);  // the shorter way, through node 0
}

TEST(SelfRepelForces, NothingRunsWhenOffAndTheStepKeepsItsBits) {
  const Model off = self_repel_model(0.0);
  const Forces f = via_grid(off, flattened_loop(44));
  for (std::size_t k = 0; k < f.nx.size(); ++k) ASSERT_EQ(f.nx[k], 0.0);
  EXPECT_EQ(self_repel_energy(off, flattened_loop(44)), 0.0);
  // The strength alone changes nothing: the default run's golden hash (simulation_test.cpp).
  Params p;
  p.f_self_repel = 40;
  Simulation sim(p);
  sim.advance(1000);
  EXPECT_EQ(hash(sim.state()), 0x68b36bb830aa5087ULL) << std::hex << hash(sim.state());
  p.d_self_repel = 0.05;  // a cutoff of 0.15 reaches nodes 3 apart on the circle (0.126)
  Simulation on(p);
  on.advance(1000);
  EXPECT_NE(hash(on.state()), 0x68b36bb830aa5087ULL);
}

// The loop alone (one resting boid far outside it), undamped, its upper and lower walls sent
// towards each other at relative speed v0: the largest relative change of kinetic + spring +
// bending + self-repulsion energy over the samples after the bounce, once no pair is within the
// cutoff. (While pairs are within it the sum is off by f d e^{-3} for each, the step of the
// potential there.) The walls must meet the repulsion, not pass through each other, and part.
double energy_error_of_a_bounce(double dt) {
  Params p;
  p.n_boids = 1;
  p.gamma_damp = 0;
  p.dt = dt;
  p.d_self_repel = 0.03;
  p.f_self_repel = 20;
  State s = initial_state(p);
  s.x[0] = s.y[0] = 10, s.vx[0] = s.vy[0] = 0;
  for (int k = 0; k < p.n_nodes; ++k) s.ux[k] = 0, s.uy[k] = -0.5 * s.ny[k];
  Simulation sim(p, s);
  const Model& m = sim.model();
  auto total = [&](const State& t) {
    return kinetic_energy(m, t) + spring_energy(m, t) + bend_energy(m, t) + self_repel_energy(m, t);
  };
  const double e0 = total(sim.state());
  double worst = 0, most_repel = 0, closest = 10;
  int apart_after = 0;
  const int top = p.n_nodes / 4, bottom = 3 * p.n_nodes / 4;
  for (int k = 0; k < 80; ++k) {
    sim.advance(steps_for(0.05, dt));
    const State& t = sim.state();
    const double repel = self_repel_energy(m, t);
    most_repel = std::max(most_repel, repel);
    closest = std::min(closest, t.ny[top] - t.ny[bottom]);
    if (repel == 0 && most_repel > 0) {
      worst = std::max(worst, std::fabs(total(t) - e0) / e0);
      ++apart_after;
    }
  }
  EXPECT_GT(most_repel, 0.2 * e0) << "dt " << dt;  // the walls met the repulsion
  EXPECT_GT(closest, 0.0) << "dt " << dt;          // did not pass through each other
  EXPECT_GT(apart_after, 5) << "dt " << dt;        // and came apart again
  return worst;
}

// The force is the gradient of the energy: what the run loses is the integrator's own error,
// which falls with dt (the force steps at the cutoff, so the order is about one).
TEST(SelfRepelForces, AConservativeBounceKeepsTheEnergyAsDtFalls) {
  const double coarse = energy_error_of_a_bounce(0.001), fine = energy_error_of_a_bounce(0.00025);
  EXPECT_LT(coarse, 1e-2);
  EXPECT_LT(fine, 0.5 * coarse) << coarse << " then " << fine;
}

}  // namespace
}  // namespace boidloop
