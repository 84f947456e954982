#include "analysis/run_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/timeseries.hpp"
#include "core/initial.hpp"
#include "core/simulation.hpp"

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

// A figure eight from t = 2 on: the boundary has no shape, whatever its spectrum says.
TEST(RunAnalysis, ALoopThatCrossedItselfHasNoShapeAndSaysWhen) {
  std::vector<ClassifySample> samples = growing_sprocket();
  State eight = initial_state(Params{});
  for (int k = 0; k < eight.n_nodes(); ++k) eight.ny[k] *= eight.nx[k];  // (cos t, sin(2t)/2)
  const Observables crossed = observe(eight);
  ASSERT_EQ(crossed.loop_crossed, 1);
  for (ClassifySample& s : samples)
    if (s.t >= 2) s.obs.loop_crossed = 1;
  Params p;
  p.circulating_border = -1;
  const RunAnalysis a = analyze_run(p, samples);
  EXPECT_NEAR(a.loop_crossed_at, 2.0, 1e-12);
  EXPECT_EQ(a.classification.boundary, "unclassified");
  EXPECT_EQ(a.classification.reason, "loop crossed itself at t = 2");
  EXPECT_EQ(a.classification.flock, "circulating");  // the flock keeps its label
  EXPECT_TRUE(std::isnan(analyze_run(p, growing_sprocket()).loop_crossed_at));
}

// A loop that drifts at U = (0.3, -0.4) and turns at 0.2 / t_R: its centroid speed, net
// displacement and rotation rate, and a ballistic MSD (no crossover to fit).
TEST(RunAnalysis, LocomotionOfADriftingTurningLoop) {
  std::vector<ClassifySample> samples;
  State s = initial_state(Params{});
  const State start = s;
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    for (int i = 0; i < s.n_nodes(); ++i) {
      s.nx[i] = start.nx[i] + 0.3 * t, s.ny[i] = start.ny[i] - 0.4 * t;
      s.ux[i] = 0.3 - 0.2 * start.ny[i], s.uy[i] = -0.4 + 0.2 * start.nx[i];
    }
    s.step = 20 * k;
    samples.push_back(make_sample(s, t));
  }
  const Locomotion l = analyze_run(Params{}, samples).locomotion;
  EXPECT_NEAR(l.mean_centroid_speed, 0.5, 1e-12);
  EXPECT_NEAR(l.displacement_x, 6.0, 1e-9);
  EXPECT_NEAR(l.displacement_y, -8.0, 1e-9);
  EXPECT_NEAR(l.net_displacement, 10.0, 1e-9);
  EXPECT_NEAR(l.rotation_rate, 0.2, 1e-12);
  ASSERT_FALSE(l.msd.lag.empty());
  EXPECT_NEAR(l.msd.lag.back(), 2.0, 1e-9);  // a tenth of the run
  EXPECT_NEAR(l.msd.msd.back(), 0.25 * 4.0, 1e-9);
  EXPECT_FALSE(l.fit.ok);
}

// The viewer's preset fig1d, run 11 (web/page/presets.js numbers runs from 1: d_align =
// 0.01 * 1.6^10 = 1.1, still start, seed 1, every other key its default): a light loop that the
// flock folds until it passes through itself a few t_R in. With d_self_repel = 0.03 (the default
// f_self_repel) it does not over 50 t_R (docs/model.md, Extensions, says why this value).
std::vector<ClassifySample> fig1d_run_11(double d_self_repel, bool stop_at_crossing) {
  Params p;
  p.start = Start::still;
  p.d_align = 0.01 * std::pow(1.6, 10);
  p.d_self_repel = d_self_repel;
  Simulation sim(p);
  TimeSeries ts(ObserveOptions{p.border_band});
  ts.record(sim.state(), p.dt);
  const std::int64_t steps = steps_for(50, p.dt);
  while (sim.step_count() < steps) {
    sim.advance(p.sample_every);
    ts.record(sim.state(), p.dt);
    if (stop_at_crossing && ts.samples().back().obs.loop_crossed) break;
  }
  return {ts.samples().begin(), ts.samples().end()};
}

TEST(RunAnalysis, Fig1dRun11CrossesItselfWithoutSelfRepulsionAndNotWithIt) {
  Params p;
  const std::vector<ClassifySample> free = fig1d_run_11(0, true);
  const RunAnalysis a = analyze_run(p, free);
  ASSERT_TRUE(std::isfinite(a.loop_crossed_at)) << "no crossing by t = " << free.back().t;
  EXPECT_GT(a.loop_crossed_at, 1.0);  // a fold, not a start that is crossed already
  EXPECT_LT(a.loop_crossed_at, 50.0);
  EXPECT_EQ(a.classification.boundary, "unclassified");
  EXPECT_NE(a.classification.reason.find("loop crossed itself at t = "), std::string::npos);

  const std::vector<ClassifySample> repelled = fig1d_run_11(0.03, false);
  EXPECT_NEAR(repelled.back().t, 50.0, 1e-9);
  const RunAnalysis b = analyze_run(p, repelled);
  EXPECT_TRUE(std::isnan(b.loop_crossed_at)) << "crossed at t = " << b.loop_crossed_at;
  EXPECT_NE(b.classification.boundary, "unclassified") << b.classification.reason;
}

}  // namespace
}  // namespace boidloop
