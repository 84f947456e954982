#include "core/boundary_forces.hpp"

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "core/initial.hpp"
#include "core/loop_profile.hpp"
#include "force_test_support.hpp"
#include "test_states.hpp"

namespace boidloop {
namespace {

Forces boundary(const Model& m, const State& s) {
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  add_boundary_forces(m, s, f, 1);
  return f;
}

void expect_minus_gradient(const Model& m, const State& s,
                           const std::function<double(const State&)>& energy) {
  const Forces f = boundary(m, s);
  for (int i = 0; i < s.n_nodes(); i += 7) {
    const double gx = testing::minus_gradient(energy, s, &State::nx, i);
    const double gy = testing::minus_gradient(energy, s, &State::ny, i);
    EXPECT_LE(testing::vector_rel(gx, gy, f.nx[i], f.ny[i]), 1e-6) << "node " << i;
  }
}

TEST(BoundaryForces, BendingOfEq15IsMinusTheGradientOfEq14) {
  Model m = derive(Params{});
  m.k_s = 0, m.gamma_damp = 0;
  const State s = testing::random_state(0, 150, 21, 0.05);
  expect_minus_gradient(m, s, [&](const State& t) { return bend_energy(m, t); });
}

TEST(BoundaryForces, SpringsAreMinusTheGradientOfEq17) {
  Model m = derive(Params{});
  m.alpha_bend = 0, m.gamma_damp = 0;
  const State s = testing::random_state(0, 150, 22, 0.05);
  expect_minus_gradient(m, s, [&](const State& t) { return spring_energy(m, t); });
}

TEST(BoundaryForces, BendingAndSpringsConserveMomentum) {
  Model m = derive(Params{});
  m.gamma_damp = 0;
  const State s = testing::random_state(0, 150, 23, 0.05);
  const Forces f = boundary(m, s);
  double sx = 0, sy = 0, scale = 0;
  for (int i = 0; i < 150; ++i) sx += f.nx[i], sy += f.ny[i], scale += std::hypot(f.nx[i], f.ny[i]);
  EXPECT_LT(std::hypot(sx, sy), 1e-13 * scale);
}

TEST(BoundaryForces, DampingIsMinusMassGammaVelocity) {
  Model m = derive(Params{});
  m.alpha_bend = 0, m.k_s = 0;
  const State s = testing::random_state(0, 20, 24);
  const Forces f = boundary(m, s);
  for (int i = 0; i < 20; ++i) {
    EXPECT_DOUBLE_EQ(f.nx[i], -m.m_node * m.gamma_damp * s.ux[i]);
    EXPECT_DOUBLE_EQ(f.ny[i], -m.m_node * m.gamma_damp * s.uy[i]);
  }
}

TEST(BoundaryForces, ACircleFeelsOnlyAUniformInwardBendingPull) {
  // The stencil of Eq. (15) on a circle gives (2 - 2 cos(Ds/R))^2 y_i: a small radial pull that the
  // springs balance; every node feels the same.
  const Model m = derive(Params{});
  const State s = initial_state(Params{});
  const Forces f = boundary(m, s);
  const double c = 2 - 2 * std::cos(m.delta_s);
  const double expected = m.alpha_bend / std::pow(m.delta_s, 3) * c * c;
  double spring_stretch = 2 * std::sin(m.delta_s / 2) - m.delta_s;  // chord is shorter than rest
  const double spring_radial = -2 * m.k_s * spring_stretch * std::sin(m.delta_s / 2);
  for (int i = 0; i < 150; ++i) {
    const double radial = f.nx[i] * s.nx[i] + f.ny[i] * s.ny[i];
    EXPECT_NEAR(radial, -expected + spring_radial, 1e-9);
    EXPECT_NEAR(-f.nx[i] * s.ny[i] + f.ny[i] * s.nx[i], 0.0, 1e-10);
  }
}

// Factors that vary by a factor of ten along the loop, none equal to its neighbour.
LoopProfile varying(int n, std::uint64_t seed) {
  LoopProfile f;
  for (int i = 0; i < n; ++i) {
    const double u = std::sin(1.7 * i + static_cast<double>(seed));
    f.bend.push_back(0.55 + 0.45 * u);
    f.mass.push_back(1.0 + 0.4 * std::cos(0.9 * i));
    f.spring.push_back(5.5 + 4.5 * std::sin(2.3 * i + 1));
  }
  return f;
}

Params profiled_params() {
  Params p;
  p.alpha_bend_profile = p.mass_profile = p.k_spring_profile = "(varying)";
  return p;
}

TEST(BoundaryForces, BendingWithAlphaByNodeIsMinusTheGradientOfItsEnergy) {
  Model m = derive(profiled_params(), varying(150, 3));
  ASSERT_TRUE(m.profiled());
  std::fill(m.k_s_spring.begin(), m.k_s_spring.end(), 0.0);
  m.gamma_damp = 0;
  const State s = testing::random_state(0, 150, 31, 0.05);
  expect_minus_gradient(m, s, [&](const State& t) { return bend_energy(m, t); });
}

TEST(BoundaryForces, SpringsWithKBySpringAreMinusTheGradientOfTheirEnergy) {
  Model m = derive(profiled_params(), varying(150, 4));
  std::fill(m.alpha_node.begin(), m.alpha_node.end(), 0.0);
  m.gamma_damp = 0;
  const State s = testing::random_state(0, 150, 32, 0.05);
  expect_minus_gradient(m, s, [&](const State& t) { return spring_energy(m, t); });
}

TEST(BoundaryForces, AVaryingLoopConservesMomentumAndDampsWithEachNodesMass) {
  Model m = derive(profiled_params(), varying(150, 5));
  const State s = testing::random_state(0, 150, 33, 0.05);
  m.gamma_damp = 0;
  const Forces f = boundary(m, s);
  double sx = 0, sy = 0, scale = 0;
  for (int i = 0; i < 150; ++i) sx += f.nx[i], sy += f.ny[i], scale += std::hypot(f.nx[i], f.ny[i]);
  EXPECT_LT(std::hypot(sx, sy), 1e-13 * scale);

  m.gamma_damp = 0.3;
  std::fill(m.alpha_node.begin(), m.alpha_node.end(), 0.0);
  std::fill(m.k_s_spring.begin(), m.k_s_spring.end(), 0.0);
  const Forces d = boundary(m, s);
  for (int i = 0; i < 150; ++i) EXPECT_DOUBLE_EQ(d.nx[i], -m.m_nodes[i] * 0.3 * s.ux[i]);
}

TEST(BoundaryForces, UniformFactorsGiveTheBitsOfNoProfile) {
  // Factors all equal fold into alpha_bend and k_s: the forces of the unprofiled loop, bit for
  // bit (a factor of 1 leaves them as they are; any mass factor is scaled to mean 1).
  Params p;
  p.alpha_bend_profile = p.mass_profile = p.k_spring_profile = "1";
  LoopProfile ones{std::vector<double>(150, 1.0), std::vector<double>(150, 0.3),
                   std::vector<double>(150, 1.0)};
  const Model plain = derive(Params{});
  const Model folded = derive(p, ones);
  EXPECT_FALSE(folded.profiled());
  const State s = testing::random_state(0, 150, 34, 0.05);
  const Forces a = boundary(plain, s), b = boundary(folded, s);
  EXPECT_EQ(a.nx, b.nx);
  EXPECT_EQ(a.ny, b.ny);
}

}  // namespace
}  // namespace boidloop
