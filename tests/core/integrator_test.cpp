#include "core/integrator.hpp"

#include <gtest/gtest.h>

namespace boidloop {
namespace {

State one_of_each() {
  State s;
  s.resize(1, 1);
  s.x = {1}, s.vx = {2}, s.nx = {3}, s.ux = {4};
  return s;
}

TEST(Integrator, SemiImplicitMovesWithTheNewVelocity) {
  Model m = derive(Params{});
  State s = one_of_each();
  Forces f;
  f.reset(1, 1);
  f.bx = {0.5}, f.nx = {-0.25};
  integrate(m, f, s, 1);
  const double vb = 2 + m.dt / m.m_boid * 0.5, vn = 4 + m.dt / m.m_node * -0.25;
  EXPECT_DOUBLE_EQ(s.vx[0], vb);
  EXPECT_DOUBLE_EQ(s.x[0], 1 + m.dt * vb);
  EXPECT_DOUBLE_EQ(s.ux[0], vn);
  EXPECT_DOUBLE_EQ(s.nx[0], 3 + m.dt * vn);
  EXPECT_EQ(s.step, 1);
}

TEST(Integrator, ExplicitEulerMovesWithTheOldVelocity) {
  Model m = derive(Params{});
  m.integrator = Integrator::explicit_euler;
  State s = one_of_each();
  Forces f;
  f.reset(1, 1);
  f.bx = {0.5};
  integrate(m, f, s, 1);
  EXPECT_DOUBLE_EQ(s.x[0], 1 + m.dt * 2);
  EXPECT_DOUBLE_EQ(s.vx[0], 2 + m.dt / m.m_boid * 0.5);
}

TEST(Integrator, SemiImplicitOscillatorIsStableBelowOmegaDtTwoAndNotAbove) {
  // A node on a spring to a fixed point: x'' = -omega^2 x, amplitude bounded iff omega dt < 2.
  for (double omega_dt : {1.9, 2.1}) {
    Model m = derive(Params{});
    State s = one_of_each();
    s.nx = {1}, s.ux = {0};
    const double omega2 = omega_dt * omega_dt / (m.dt * m.dt);
    double amax = 0;
    for (int k = 0; k < 2000; ++k) {
      Forces f;
      f.reset(1, 1);
      f.nx = {-m.m_node * omega2 * s.nx[0]};
      integrate(m, f, s, 1);
      amax = std::max(amax, std::fabs(s.nx[0]));
    }
    if (omega_dt < 2)
      EXPECT_LT(amax, 20.0);
    else
      EXPECT_GT(amax, 1e10);
  }
}

}  // namespace
}  // namespace boidloop
