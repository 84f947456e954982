#include "core/energy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/initial.hpp"

namespace boidloop {
namespace {

TEST(Energy, BendingEnergyOfEq14IsHalfTheSquaredDiscreteCurvature) {
  // Eq. (14) equals sum (alpha/2) |y''|^2 Ds with y'' of Eq. (13).
  const Model m = derive(Params{});
  State s = initial_state(Params{});
  for (int k = 0; k < s.n_nodes(); ++k) s.nx[k] *= 1 + 0.01 * std::cos(3.0 * k);
  const int n = s.n_nodes();
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const int a = (i + n - 1) % n, b = (i + 1) % n;
    const double cx = (s.nx[a] + s.nx[b] - 2 * s.nx[i]) / (m.delta_s * m.delta_s);
    const double cy = (s.ny[a] + s.ny[b] - 2 * s.ny[i]) / (m.delta_s * m.delta_s);
    e += 0.5 * m.alpha_bend * (cx * cx + cy * cy) * m.delta_s;
  }
  EXPECT_NEAR(bend_energy(m, s), e, 1e-12 * e);
}

TEST(Energy, SpringsAtRestLengthStoreNothing) {
  const Model m = derive(Params{});
  State s;
  s.resize(1, 4);
  const double d = m.delta_s;
  s.nx = {0, d, d, 0}, s.ny = {0, 0, d, d};
  EXPECT_NEAR(spring_energy(m, s), 0.0, 1e-20);
  s.nx[1] = 2 * d;  // two springs stretched to sqrt(2) d... and d
  EXPECT_GT(spring_energy(m, s), 0.0);
}

TEST(Energy, PairPotentialsAndKinetic) {
  const Model m = derive(Params{});
  State s;
  s.resize(2, 5);
  s.x = {0, 0.05}, s.y = {0, 0};
  s.vx = {1, 0}, s.vy = {0, 2};
  for (int k = 0; k < 5; ++k) s.nx[k] = 10 + k, s.ny[k] = 0;
  EXPECT_NEAR(repel_energy(m, s), m.m_boid * m.u_repel * std::exp(-0.5), 1e-15);
  EXPECT_EQ(interact_energy(m, s), 0.0);
  s.nx[0] = 0.07, s.ny[0] = 0;  // 0.02 from boid 1, 0.07 (beyond 3 d_interact) from boid 0
  EXPECT_NEAR(interact_energy(m, s), m.f_interact * m.d_interact * std::exp(-1.0), 1e-15);
  EXPECT_NEAR(kinetic_energy(m, s), 0.5 * m.m_boid * 5, 1e-15);
}

}  // namespace
}  // namespace boidloop
