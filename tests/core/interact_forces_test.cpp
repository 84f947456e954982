#include "core/interact_forces.hpp"

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "force_test_support.hpp"
#include "test_states.hpp"

namespace boidloop {
namespace {

// Boids hugging the loop so that many node-boid pairs are within 3 d_interact.
State boids_at_the_wall(std::uint64_t seed) {
  State s = testing::random_state(300, 150, seed, 0.005);
  for (int i = 0; i < 300; ++i) {
    const double th = 2 * M_PI * rng::uniform(seed, 5000 + i, 0);
    const double r = 1 - 0.06 * rng::uniform(seed, 5000 + i, 1);
    s.x[i] = r * std::cos(th);
    s.y[i] = r * std::sin(th);
  }
  return s;
}

Forces via_grid(const Model& m, const State& s) {
  NeighbourGrid g;
  g.build(m, s);
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  ForceScratch scratch;
  add_interact_forces(m, g, scratch, f, 1);
  return f;
}

TEST(InteractForces, AreMinusTheGradientOfTheirPotential) {
  const Model m = derive(Params{});
  const State s = boids_at_the_wall(31);
  const Forces f = via_grid(m, s);
  auto energy = [&](const State& t) { return interact_energy(m, t); };
  int checked = 0;
  for (int i = 0; i < 300; i += 7)
    checked += testing::expect_minus_gradient(energy, s, &State::x, &State::y, i, f.bx[i], f.by[i],
                                              "boid");
  for (int k = 0; k < 150; k += 5)
    checked += testing::expect_minus_gradient(energy, s, &State::nx, &State::ny, k, f.nx[k],
                                              f.ny[k], "node");
  EXPECT_GT(checked, 30);
}

TEST(InteractForces, AreEqualAndOpposite) {
  const Model m = derive(Params{});
  const Forces f = via_grid(m, boids_at_the_wall(32));
  double sx = 0, sy = 0, scale = 0;
  for (int i = 0; i < 300; ++i) sx += f.bx[i], sy += f.by[i], scale += std::hypot(f.bx[i], f.by[i]);
  for (int k = 0; k < 150; ++k) sx += f.nx[k], sy += f.ny[k];
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(std::hypot(sx, sy), 1e-14 * scale);
}

TEST(InteractForces, GridEqualsAllPairs) {
  // d_align sets the cell size (with 3.3 the grid is a single cell); d_interact = 0.1 puts the
  // node-boid cutoff, 0.3, three cells away.
  for (auto [d_align, d_interact] : {std::pair{0.2, 0.02}, {3.3, 0.02}, {0.2, 0.1}}) {
    Params p;
    p.d_align = d_align;
    p.d_interact = d_interact;
    const Model m = derive(p);
    const State s = boids_at_the_wall(33);
    const Forces a = via_grid(m, s);
    Forces b;
    b.reset(s.n_boids(), s.n_nodes());
    add_interact_forces_all_pairs(m, s, b);
    for (int i = 0; i < 300; ++i) {
      EXPECT_NEAR(a.bx[i], b.bx[i], 1e-13) << "d_interact " << d_interact << " boid " << i;
      EXPECT_NEAR(a.by[i], b.by[i], 1e-13) << "d_interact " << d_interact << " boid " << i;
    }
    for (int k = 0; k < 150; ++k) {
      EXPECT_NEAR(a.nx[k], b.nx[k], 1e-13) << "d_interact " << d_interact << " node " << k;
      EXPECT_NEAR(a.ny[k], b.ny[k], 1e-13) << "d_interact " << d_interact << " node " << k;
    }
  }
}

TEST(InteractForces, PushTheBoidAwayFromTheNode) {
  const Model m = derive(Params{});
  State s;
  s.resize(1, 5);
  s.x = {0.03};
  s.y = {0.0};
  s.nx = {0, 5, 5, 5, 5};
  s.ny = {0, 5, 6, 7, 8};
  Forces f;
  f.reset(1, 5);
  add_interact_forces_all_pairs(m, s, f);
  EXPECT_NEAR(f.bx[0], m.f_interact * std::exp(-0.03 / m.d_interact), 1e-15);
  EXPECT_EQ(f.nx[0], -f.bx[0]);
}

}  // namespace
}  // namespace boidloop
