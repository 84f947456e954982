#include "analysis/run_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/initial.hpp"

namespace boidloop {
namespace {

// A loop whose mode-5 corrugation grows as e^{0.3 t} from 1e-4 while the boids rotate rigidly.
std::vector<ClassifySample> growing_sprocket() {
  Params p;
  p.n_boids = 200;
  State s = initial_state(p);
  std::vector<ClassifySample> out;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.1 * k;
    const double eps = std::min(1e-4 * std::exp(0.3 * t), 0.1);
    for (int i = 0; i < s.n_nodes(); ++i) {
      const double th = 2 * std::numbers::pi * i / s.n_nodes();
      s.nx[i] = (1 + eps * std::cos(5 * th)) * std::cos(th);
      s.ny[i] = (1 + eps * std::cos(5 * th)) * std::sin(th);
    }
    for (int i = 0; i < s.n_boids(); ++i) s.vx[i] = -s.y[i] * 1.2, s.vy[i] = s.x[i] * 1.2;
    s.step = k * 20;
    out.push_back(make_sample(s, t));
  }
  return out;
}

TEST(RunAnalysis, AveragesClassifiesAndFitsTheGrowth) {
  Params p;
  p.circulating_border = -1;  // any flock: the constructed boids fill the disc
  const auto samples = growing_sprocket();
  const RunAnalysis a = analyze_run(p, samples);
  EXPECT_NEAR(a.means.t_end - a.means.t_start, 10.0, 1e-9);
  EXPECT_EQ(a.means.n_samples, 101);
  double expected = 0;  // A_5 = eps R averaged over the window t in [20, 30]
  for (int k = 200; k <= 300; ++k) expected += std::min(1e-4 * std::exp(0.03 * k), 0.1) / 101;
  EXPECT_NEAR(a.means.band_3_7, expected, 1e-3 * expected);
  EXPECT_EQ(a.classification.flock, "circulating");
  EXPECT_EQ(a.classification.boundary, "sprocket");
  EXPECT_EQ(a.classification.sprocket_m, 5);
  EXPECT_EQ(a.dominant.m, 5);
  ASSERT_TRUE(a.growth_3_7.growth) << a.growth_3_7.reason;
  EXPECT_NEAR(a.growth_3_7.gamma, 0.3, 0.015);
  EXPECT_NEAR(a.theory.k_crit_R, 37.8, 0.05);
  EXPECT_NEAR(a.theory.delta_lag_3_7, 0.15, 0.01);  // Eq. (31) at the defaults: gamma = 2 delta
}

TEST(RunAnalysis, ThresholdsAndWindowComeFromTheAnalysisKeys) {
  Params p;
  p.window = 5;
  p.sprocket_min = 0.5;  // a 10% corrugation is then no sprocket
  const RunAnalysis a = analyze_run(p, growing_sprocket());
  EXPECT_NEAR(a.means.t_end - a.means.t_start, 5.0, 1e-9);
  EXPECT_EQ(a.classification.boundary, "irregular");
  EXPECT_EQ(a.classification.thresholds.sprocket_min, 0.5);
}

}  // namespace
}  // namespace boidloop
