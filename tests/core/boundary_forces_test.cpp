#include "core/boundary_forces.hpp"

#include <gtest/gtest.h>

#include "core/energy.hpp"
#include "core/initial.hpp"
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

}  // namespace
}  // namespace boidloop
