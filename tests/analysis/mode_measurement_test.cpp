#include "analysis/mode_measurement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace boidloop {
namespace {

using cd = std::complex<double>;

// Mode 3 travels counter-clockwise at omega on the loop, which turns at Omega, and grows at
// gamma; the pressure answers with beta and a lag delta that feeds it.
TEST(ModeMeasurement, RecoversAWaveOnATurningLoopAndItsPressure) {
  const double omega = 1.2, turn = 0.04, gamma = 0.25, tension = 0.2, beta = 0.5, delta = 0.1;
  const int m = 3;
  ModeSeries ms(5);
  std::vector<FrameModes> frames;
  for (int j = 0; j <= 600; ++j) {
    const double t = 0.05 * j;
    ModeVector c(6, 0.0);
    c[0] = 1;
    c[m] = 1e-4 * std::exp(cd(gamma, -(omega + m * turn)) * t);
    c[5] = 1e-9 * std::exp(cd(0, 2.0) * t);
    ms.append({10 * j, t, turn, c});
    if (j % 10 == 0) {
      ModeVector pm(6, 0.0);
      pm[m] = tension * m * m * cd(beta, -delta) * c[m];
      frames.push_back({t, c, pm, tension});
    }
  }
  const RunModes run = measure_modes(Params{}, ms, frames, 1, 2, 5);
  ASSERT_EQ(run.modes.size(), 4u);
  EXPECT_NEAR(run.tension, tension, 1e-12);
  const ModeMeasurement& r = run.modes[m - 2];
  ASSERT_TRUE(r.growth.growth) << r.growth.reason;
  EXPECT_NEAR(r.growth.gamma, gamma, 0.02 * gamma);
  EXPECT_NEAR(r.omega, omega, 0.02 * omega);
  EXPECT_NEAR(r.phase_velocity, omega / m, 0.02 * omega / m);
  EXPECT_GE(r.frames, 5);
  EXPECT_NEAR(r.response.beta, beta, 1e-9);
  EXPECT_NEAR(r.response.delta, delta, 1e-9);
  EXPECT_NEAR(r.delta_eq28, delta, 1e-9);  // slower than the boids: sign(v0 - u) = +1
  EXPECT_GT(r.solver.growth(), 0);
  EXPECT_GT(r.solver.omega(), 0);
  EXPECT_GT(r.gamma_eq30, 0);
  // A clockwise flow sees the same wave running against it.
  EXPECT_LT(measure_modes(Params{}, ms, frames, -1, 3, 3).modes[0].along_flow, 0);
}

TEST(ModeMeasurement, TooFewSamplesMeasureNothing) {
  EXPECT_TRUE(measure_modes(Params{}, ModeSeries(5), {}, 1).modes.empty());
}

}  // namespace
}  // namespace boidloop
