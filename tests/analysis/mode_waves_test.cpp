#include "analysis/mode_waves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using cd = std::complex<double>;

struct Series {
  std::vector<double> t;
  std::vector<cd> c;
};

// n samples dt apart of f(t), plus complex white noise of standard deviation `noise` times
// |f(t)|.
template <class F>
Series sample(F f, int n, double dt, double noise = 0) {
  Series s;
  for (int j = 0; j < n; ++j) {
    const double t = j * dt;
    const cd v = f(t);
    s.t.push_back(t);
    s.c.push_back(v +
                  noise * std::abs(v) * cd(testing::gaussian(3, 1, j), testing::gaussian(3, 2, j)));
  }
  return s;
}

TEST(ModeWaves, ATravellingWaveHasItsFrequencyAndGrowth) {
  const double omega = 2.5, gamma = 0.3;
  const Series s =
      sample([=](double t) { return 1e-3 * std::exp(cd(gamma, -omega) * t); }, 400, 0.05, 0.02);
  const ModeWave w = wave_frequencies(s.t, s.c);
  EXPECT_NEAR(w.omega_ccw, omega, 0.02 * omega);
  EXPECT_LT(w.amp_cw, 0.05 * w.amp_ccw);
  EXPECT_DOUBLE_EQ(w.dominant(), w.omega_ccw);
  const GrowthFit g = mode_growth(s.t, s.c, w.dominant());
  ASSERT_TRUE(g.growth) << g.reason;
  EXPECT_NEAR(g.gamma, gamma, 0.02 * gamma);
}

TEST(ModeWaves, AClockwiseWaveHasANegativeFrequency) {
  const Series s = sample([](double t) { return std::exp(cd(0, 1.3) * t); }, 300, 0.05);
  const ModeWave w = wave_frequencies(s.t, s.c);
  EXPECT_NEAR(w.omega_cw, -1.3, 1e-6);
  EXPECT_NEAR(w.amp_cw, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(w.dominant(), w.omega_cw);
}

TEST(ModeWaves, AStandingWaveHasBothPartsAndItsGrowth) {
  // A cos(m theta) cos(omega t) e^{gamma t}: c = A e^{gamma t} cos(omega t) e^{i phi}.
  const double omega = 3.0, gamma = 0.2;
  const Series s = sample(
      [=](double t) {
        return 1e-4 * std::exp(gamma * t) * std::cos(omega * t) * std::polar(1.0, 0.7);
      },
      600, 0.05);
  const ModeWave w = wave_frequencies(s.t, s.c);
  EXPECT_NEAR(w.omega_ccw, omega, 0.02 * omega);
  EXPECT_NEAR(w.omega_cw, -omega, 0.02 * omega);
  EXPECT_NEAR(w.amp_ccw / w.amp_cw, 1.0, 0.02);
  const GrowthFit g = mode_growth(s.t, s.c, w.dominant());
  ASSERT_TRUE(g.growth) << g.reason;
  EXPECT_NEAR(g.gamma, gamma, 0.02 * gamma);
}

TEST(ModeWaves, TwoPartsOfDifferentFrequencies) {
  const Series s =
      sample([](double t) { return std::exp(cd(0, -3.0) * t) + 0.4 * std::exp(cd(0, 1.7) * t); },
             500, 0.04);
  const ModeWave w = wave_frequencies(s.t, s.c);
  EXPECT_NEAR(w.omega_ccw, 3.0, 0.02 * 3.0);
  EXPECT_NEAR(w.omega_cw, -1.7, 0.02 * 1.7);
  EXPECT_NEAR(w.amp_ccw, 1.0, 0.02);
  EXPECT_NEAR(w.amp_cw, 0.4, 0.02 * 0.4);
}

TEST(ModeWaves, ADecayingWaveDoesNotGrow) {
  const Series s = sample([](double t) { return std::exp(cd(-0.3, -2.0) * t); }, 400, 0.05);
  EXPECT_FALSE(mode_growth(s.t, s.c, 2.0).growth);
}

TEST(ModeWaves, TooShortASeriesHasNoWave) {
  const std::vector<double> t = {0, 1, 2};
  const std::vector<cd> c = {1, 1, 1};
  const ModeWave w = wave_frequencies(t, c);
  EXPECT_EQ(w.amp_ccw, 0.0);
  EXPECT_EQ(w.amp_cw, 0.0);
}

TEST(ModeWaves, TheEnvelopeOfATravellingWaveIsSmooth) {
  const double omega = 2.0;
  const Series s = sample([=](double t) { return std::exp(cd(0, -omega) * t); }, 200, 0.01);
  const std::vector<double> e = mode_envelope(s.t, s.c, omega);
  for (std::size_t j = 1; j + 1 < e.size(); ++j) EXPECT_NEAR(e[j], 2.0, 1e-3) << j;
}

}  // namespace
}  // namespace boidloop
