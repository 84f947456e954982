#include "analysis/mode_series.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

// A wave r = 1 + eps cos(3 theta - omega t) on a loop turning rigidly at Omega.
State wave_state(double t, double omega, double turn_rate, std::int64_t step) {
  State s;
  testing::set_ring(
      s, 120, [=](double th) { return 1 + 0.01 * std::cos(3 * th - omega * t); }, 0, 0,
      turn_rate * t);
  for (int i = 0; i < s.n_nodes(); ++i)
    s.ux[i] = -turn_rate * s.ny[i], s.uy[i] = turn_rate * s.nx[i];
  s.step = step;
  return s;
}

TEST(ModeSeries, RecordsTheModesAndTheRotationOfEachSample) {
  const double dt = 0.01, omega = 0.8, turn = 0.05;
  ModeSeries ms(10);
  for (int k = 0; k < 5; ++k) ms.record(wave_state(10 * k * dt, omega, turn, 10 * k), dt);
  ASSERT_EQ(ms.samples().size(), 5u);
  const std::vector<double> t = ms.times();
  EXPECT_DOUBLE_EQ(t[3], 0.3);
  const auto c3 = ms.series(3);
  // In the fixed frame the pattern's phase turns at omega + 3 Omega.
  EXPECT_NEAR(std::arg(c3[2] / c3[1]), -(omega + 3 * turn) * 0.1, 1e-6);
  EXPECT_NEAR(std::abs(c3[4]), 0.01, 1e-5);
  EXPECT_NEAR(ms.mean_rotation(0, 1), turn, 1e-12);
  EXPECT_EQ(ms.series(99)[0], std::complex<double>(0));
}

}  // namespace
}  // namespace boidloop
