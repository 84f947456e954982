#include "analysis/complex_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/boundary_modes.hpp"
#include "analysis_test_states.hpp"
#include "core/params.hpp"

namespace boidloop {
namespace {

using testing::pi;

TEST(ComplexModes, ARingWithOneModeHasItsAmplitudeAndPhase) {
  State s;
  testing::set_ring(s, 150, [](double th) { return 1 + 0.04 * std::cos(5 * th + 0.4); });
  const ModeVector c = displacement_modes(s, 40);
  ASSERT_EQ(c.size(), 41u);
  EXPECT_NEAR(c[0].real(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(c[5]), 0.04, 1e-4 * 0.04);
  EXPECT_NEAR(std::arg(c[5]), 0.4, 1e-3);
  for (int m = 1; m <= 40; ++m)
    if (m != 5) {
      EXPECT_LT(std::abs(c[m]), 1e-3 * 0.04) << "m = " << m;
    }
}

TEST(ComplexModes, AreTheAngleAveragedBoundaryModes) {
  State s;
  testing::set_ring(s, 150, [](double th) {
    return 1 + 0.03 * std::cos(2 * th + 0.4) + 0.02 * std::cos(13 * th - 1.1);
  });
  s.nx[7] += 0.01;  // unequal angles: the weights matter
  const ModeVector c = displacement_modes(s, 20);
  const BoundaryModes modes = boundary_modes(s, 20, ModeAverage::angle);
  for (int m = 1; m <= 20; ++m) {
    EXPECT_NEAR(std::abs(c[m]), modes.amplitude[m], 1e-12) << m;
    if (modes.amplitude[m] > 1e-6) {
      EXPECT_NEAR(std::arg(c[m]), modes.phase[m], 1e-9) << m;
    }
  }
}

TEST(ComplexModes, ACounterClockwiseWaveTurnsThePhaseBackwards) {
  // r = 1 + eps cos(m theta - omega t): c_m = eps e^{-i omega t}.
  const double omega = 0.7, t = 0.9;
  State s;
  testing::set_ring(s, 150, [=](double th) { return 1 + 0.02 * std::cos(3 * th - omega * t); });
  EXPECT_NEAR(std::arg(displacement_modes(s, 5)[3]), -omega * t, 1e-6);
}

// One boid just inside each of 60 nodes (spacing 0.105, beyond the cutoff 0.06 of its
// neighbours), at the depth that makes the outward force per unit length P0 (1 + 0.2 cos(3 theta
// - 0.5)): p_3 = 0.2 P0 e^{-0.5 i}.
TEST(ComplexModes, PressureModesOfAKnownProfile) {
  const Params p;
  const Model model = derive(p);
  const int n = 60;
  State s = testing::circle(n);
  const double chord = 2 * std::sin(pi / n);
  const double p0 = p.f_interact * std::exp(-1.0) / chord;
  s.x.resize(n), s.y.resize(n), s.vx.assign(n, 0), s.vy.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * pi * i / n;
    const double target = p0 * (1 + 0.2 * std::cos(3 * th - 0.5));
    const double depth = -p.d_interact * std::log(target * chord / p.f_interact);
    s.x[i] = (1 - depth) * std::cos(th), s.y[i] = (1 - depth) * std::sin(th);
  }
  const ModeVector pm = pressure_modes(model, s, 10);
  EXPECT_NEAR(pm[0].real(), p0, 1e-9 * p0);
  EXPECT_NEAR(std::abs(pm[3]), 0.2 * p0, 1e-9 * p0);
  EXPECT_NEAR(std::arg(pm[3]), -0.5, 1e-9);
  EXPECT_LT(std::abs(pm[2]), 1e-9 * p0);
}

TEST(ComplexModes, LoopRotationOfARigidTurn) {
  State s = testing::circle(100, 1.3, 0.2, -0.1);
  for (int i = 0; i < s.n_nodes(); ++i)
    s.ux[i] = -0.05 * (s.ny[i] + 0.1), s.uy[i] = 0.05 * (s.nx[i] - 0.2);
  EXPECT_NEAR(loop_rotation(s), 0.05, 1e-12);
  EXPECT_EQ(loop_rotation(State{}), 0.0);
}

}  // namespace
}  // namespace boidloop
