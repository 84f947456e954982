// The classifier on short real runs at the ends and the middle of the Fig. 1(d) series: a gas at
// weak alignment, a jammed bullet at d_align = 1.1 and the circulating default run (Table I,
// rotating start). The runs are shorter than the paper's 50 t_R but each label is settled well
// before the end; docs/classification.md gives the calibration behind the thresholds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "analysis/run_analysis.hpp"
#include "analysis/timeseries.hpp"
#include "core/params.hpp"
#include "core/simulation.hpp"

namespace boidloop {
namespace {

// Runs `p` to p.t_max, sampling every p.sample_every steps from step 0, and analyses the run.
RunAnalysis run_and_analyze(const Params& p) {
  Simulation sim(p);
  TimeSeries ts(ObserveOptions{p.border_band});
  ts.record(sim.state(), p.dt);
  const std::int64_t steps = steps_for(p.t_max, p.dt);
  for (std::int64_t done = 0; done < steps; done += p.sample_every) {
    sim.advance(std::min<std::int64_t>(p.sample_every, steps - done));
    ts.record(sim.state(), p.dt);
  }
  return analyze_run(p, ts.samples());
}

Params fig1d(double d_align, double t_max, std::uint64_t seed) {
  Params p;
  p.d_align = d_align;
  p.start = Start::still;
  p.t_max = t_max;
  p.seed = seed;
  return p;
}

// The leftmost panel of Fig. 1(d), d_align = 0.01 (d_align alpha_align / v0 = 0.03): the paper's
// gas. The boids stay unpolarised with a dispersion near v0 and fill the disc; they may drift round
// slowly, but they are not pressed against the loop as a circulating flock is.
TEST(ClassifyRuns, WeakAlignmentIsAGas) {
  for (std::uint64_t seed : {1, 2}) {
    const Params p = fig1d(0.01, 50, seed);
    const Classification c = run_and_analyze(p).classification;
    EXPECT_TRUE(c.reason.empty()) << c.reason;
    EXPECT_EQ(c.flock, "gas") << "seed " << seed << " border " << c.border_fraction;
    EXPECT_LT(c.border_fraction, c.thresholds.circulating_border);
    EXPECT_LT(c.polarization, 0.1);
    EXPECT_GT(c.dispersion, 0.85);
    EXPECT_EQ(c.max_escaped, 0);
  }
}

// The rightmost panel of Fig. 1(d): the boids jam and push the whole loop. The loop's damping
// balances their propulsion, so the bullet moves at alpha / (alpha + gamma M_nodes/M_boids) v0.
// The jam folds the light loop until it passes through itself a few t_R in (docs/model.md,
// Extensions: self-repulsion), so the boundary has no shape; the flock is still a bullet.
TEST(ClassifyRuns, LongRangeAlignmentIsABullet) {
  for (std::uint64_t seed : {1, 2}) {
    const Params p = fig1d(1.1, seed == 1 ? 30 : 25, seed);
    const RunAnalysis a = run_and_analyze(p);
    const Classification& c = a.classification;
    EXPECT_EQ(c.reason.rfind("loop crossed itself at t = ", 0), 0u) << c.reason;
    EXPECT_EQ(c.reason.find(';'), std::string::npos) << c.reason;  // and no other reason
    EXPECT_EQ(c.boundary, "unclassified");
    EXPECT_EQ(c.flock, "bullet") << "seed " << seed;
    EXPECT_LT(c.dispersion, 0.9 * c.thresholds.bullet_dispersion);
    const double v_bullet = p.alpha_align / (p.alpha_align + p.gamma_damp * p.mass_ratio);
    EXPECT_NEAR(a.means.obs.mean_speed, v_bullet, 0.03);
    EXPECT_NEAR(c.polarization, v_bullet, 0.03);
    EXPECT_FALSE(c.boundary_rotating);
  }
}

// The default run (Fig. 1(a), fifth panel): the boids circulate in the rotating start's sense
// and drag the loop round more slowly than themselves.
TEST(ClassifyRuns, DefaultRotatingRunCirculates) {
  for (std::uint64_t seed : {1, 2}) {
    Params p;
    p.t_max = 30;
    p.seed = seed;
    const Classification c = run_and_analyze(p).classification;
    EXPECT_TRUE(c.reason.empty()) << c.reason;
    EXPECT_EQ(c.flock, "circulating") << "seed " << seed;
    EXPECT_GT(c.boid_tangential, 0.6);
    EXPECT_TRUE(c.boundary_rotating);
    EXPECT_GT(c.node_tangential, c.thresholds.rotating_tangential);
    EXPECT_LT(c.node_tangential, c.boid_tangential);
    EXPECT_NE(c.boundary, "circle");  // the default loop corrugates by t = 30
  }
}

}  // namespace
}  // namespace boidloop
