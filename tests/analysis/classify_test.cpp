#include "analysis/classify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using testing::pi;
using Shape = std::function<double(double)>;

double round_shape(double) {
  return 1.0;
}

// 400 boids in the disc r < 0.8 inside a loop of shape r(theta); velocities set by `move`.
State make_state(const Shape& r, const std::function<void(State&)>& move, double turn = 0) {
  State s;
  testing::set_ring(s, 150, r, 0, 0, turn);
  testing::place_boids_in_disc(s, 400, 0.8, 9);
  move(s);
  return s;
}

// Samples every 0.5 t_R over [0, duration]; the shape turns at angular velocity `spin`.
std::vector<ClassifySample> run(const Shape& r, const std::function<void(State&)>& move,
                                double duration = 10, double spin = 0) {
  std::vector<ClassifySample> out;
  for (int k = 0; k * 0.5 <= duration + 1e-9; ++k)
    out.push_back(make_sample(make_state(r, move, spin * k * 0.5), k * 0.5));
  return out;
}

void rotate(State& s) {
  testing::rotate_boids(s, 1.0);
}

// Rigid rotation of boids pressed against a round loop: the annulus 0.8 < r < 0.97, as a
// circulating flock is (r -> the area-preserving map of the disc r < 0.8 onto the annulus).
void circulate(State& s, double omega = 1.0) {
  for (int i = 0; i < s.n_boids(); ++i) {
    const double r = std::hypot(s.x[i], s.y[i]), u = r * r / 0.64;
    const double r_new = std::sqrt(0.64 + (0.9409 - 0.64) * u);
    s.x[i] *= r_new / r, s.y[i] *= r_new / r;
  }
  testing::rotate_boids(s, omega);
}

void circulate_forward(State& s) {
  circulate(s);
}

// The shape tests below are about the boundary: they take out the flock's border criterion.
ClassifyThresholds any_border() {
  ClassifyThresholds th;
  th.circulating_border = -1;  // every flock is "at the loop"
  return th;
}

TEST(Classify, RigidRotationInACircleIsCirculating) {
  const Classification c = classify(run(round_shape, circulate_forward));
  EXPECT_GT(c.border_fraction, c.thresholds.circulating_border);
  EXPECT_TRUE(c.reason.empty()) << c.reason;
  EXPECT_EQ(c.flock, "circulating");
  EXPECT_EQ(c.boundary, "circle");
  EXPECT_FALSE(c.boundary_rotating);
  EXPECT_EQ(c.sprocket_m, 0);
  EXPECT_NEAR(c.angular_momentum, 1.0, 1e-12);
  EXPECT_GT(c.boid_tangential, 0.8);  // omega <r> for the annulus 0.8 < r < 0.97
  EXPECT_EQ(c.n_samples, 21);
  EXPECT_EQ(c.t_start, 0.0);
  EXPECT_EQ(c.t_end, 10.0);
  EXPECT_EQ(c.thresholds.circulating_tangential, ClassifyThresholds{}.circulating_tangential);

  const Classification back = classify(run(round_shape, [](State& s) { circulate(s, -1.0); }));
  EXPECT_EQ(back.flock, "circulating");
  EXPECT_LT(back.boid_tangential, -0.5);
}

TEST(Classify, UniformTranslationIsABullet) {
  const Classification c =
      classify(run(round_shape, [](State& s) { testing::translate_boids(s, 0.0, 1.0); }));
  EXPECT_EQ(c.flock, "bullet");
  EXPECT_NEAR(c.polarization, 1.0, 1e-12);
  EXPECT_NEAR(c.dispersion, 0.0, 1e-12);
}

TEST(Classify, RandomVelocitiesAreAGas) {
  const Classification c =
      classify(run(round_shape, [](State& s) { testing::random_directions(s, 12); }));
  EXPECT_EQ(c.flock, "gas");
  EXPECT_LT(c.polarization, 0.2);
  EXPECT_GT(c.dispersion, 0.9);
}

TEST(Classify, ModeTwoIsAnOval) {
  const Classification c =
      classify(run([](double th) { return 1 + 0.05 * std::cos(2 * th); }, rotate));
  EXPECT_EQ(c.boundary, "oval");
  EXPECT_EQ(c.dominant_m, 2);
  EXPECT_NEAR(c.dominant_relative, 0.05, 1e-6);
}

TEST(Classify, UnclassifyingTheBoundaryKeepsTheFlockAndGivesTheReason) {
  Classification c = classify(run([](double th) { return 1 + 0.05 * std::cos(2 * th); }, rotate));
  ASSERT_EQ(c.boundary, "oval");
  const std::string flock = c.flock;
  unclassify_boundary(c, "loop crossed itself at t = 3");
  EXPECT_EQ(c.boundary, "unclassified");
  EXPECT_EQ(c.flock, flock);
  EXPECT_EQ(c.reason, "loop crossed itself at t = 3");
  unclassify_boundary(c, "another");
  EXPECT_EQ(c.reason, "loop crossed itself at t = 3; another");
}

TEST(Classify, ARotatingDiscThatFillsTheLoopIsNoCirculatingFlock) {
  // Boids uniform in r < 0.8 turning rigidly: fast enough, but not at the loop.
  const Classification c = classify(run(round_shape, rotate));
  EXPECT_GT(std::fabs(c.boid_tangential), c.thresholds.circulating_tangential);
  EXPECT_LT(c.border_fraction, c.thresholds.circulating_border);
  EXPECT_EQ(c.flock, "gas");
}

TEST(Classify, ModeEightIsASprocket) {
  const Shape eight = [](double th) { return 1 + 0.1 * std::cos(8 * th); };
  for (double spin : {0.0, 0.3}) {  // a turning sprocket keeps its amplitudes
    const Classification c = classify(run(eight, rotate, 10, spin), any_border());
    EXPECT_EQ(c.flock, "circulating");
    EXPECT_EQ(c.boundary, "sprocket");
    EXPECT_EQ(c.sprocket_m, 8);
    EXPECT_NEAR(c.dominant_relative, 0.1, 1e-6);
    EXPECT_LT(c.second_relative, 1e-6);
  }
}

TEST(Classify, SeveralModesAreIrregular) {
  const Shape weak = [](double th) {
    return 1 + 0.04 * std::cos(3 * th) + 0.035 * std::cos(5 * th + 1) + 0.03 * std::cos(7 * th);
  };
  const Classification c = classify(run(weak, rotate));
  EXPECT_EQ(c.boundary, "irregular");  // above circle_max, below sprocket_min
  EXPECT_EQ(c.dominant_m, 3);
  EXPECT_EQ(c.sprocket_m, 0);

  const Shape rivals = [](double th) {
    return 1 + 0.08 * std::cos(3 * th) + 0.07 * std::cos(6 * th + 0.5);
  };
  const Classification r = classify(run(rivals, rotate));
  EXPECT_EQ(r.boundary, "irregular");  // strong, but m = 3 does not dominate m = 6
  EXPECT_NEAR(r.second_relative, 0.07, 1e-6);
}

TEST(Classify, MovingNodesMakeTheBoundaryRotate) {
  const auto turning = [](State& s) {
    testing::rotate_boids(s, 1.0);
    for (int i = 0; i < s.n_nodes(); ++i) s.ux[i] = -0.05 * s.ny[i], s.uy[i] = 0.05 * s.nx[i];
  };
  const Classification c = classify(run(round_shape, turning));
  EXPECT_TRUE(c.boundary_rotating);
  EXPECT_NEAR(c.node_tangential, 0.05, 1e-12);
  EXPECT_FALSE(classify(run(round_shape, rotate)).boundary_rotating);
}

TEST(Classify, EscapedBoidIsUnclassified) {
  std::vector<ClassifySample> w = run(round_shape, rotate);
  State s = make_state(round_shape, rotate);
  s.x[0] = 1.5, s.y[0] = 0;
  w[7] = make_sample(s, w[7].t);
  const Classification c = classify(w);
  EXPECT_EQ(c.flock, "unclassified");
  EXPECT_EQ(c.boundary, "unclassified");
  EXPECT_EQ(c.max_escaped, 1);
  EXPECT_NE(c.reason.find("escaped"), std::string::npos) << c.reason;
}

TEST(Classify, ShortOrBrokenWindowsAreUnclassified) {
  const Classification few = classify(run(round_shape, rotate, 3));  // 7 samples over 3 t_R
  EXPECT_EQ(few.flock, "unclassified");
  EXPECT_NE(few.reason.find("samples"), std::string::npos) << few.reason;
  EXPECT_NE(few.reason.find("shorter"), std::string::npos) << few.reason;
  EXPECT_NE(classify({}).reason, "");

  std::vector<ClassifySample> w = run(round_shape, rotate);
  w[3].obs.polarization = std::numeric_limits<double>::quiet_NaN();
  const Classification nan = classify(w);
  EXPECT_EQ(nan.flock, "unclassified");
  EXPECT_NE(nan.reason.find("non-finite"), std::string::npos) << nan.reason;
}

TEST(Classify, ThresholdsCanBeMoved) {
  ClassifyThresholds th;
  th.circulating_tangential = 0.9;  // faster than the rotation
  EXPECT_EQ(classify(run(round_shape, rotate), th).flock, "gas");
  th.min_duration = 20;
  EXPECT_EQ(classify(run(round_shape, rotate), th).flock, "unclassified");
}

// Window means as the flock rules read them.
Classification means(double polarization, double dispersion, double tangential, double border) {
  Classification c;
  c.polarization = polarization, c.dispersion = dispersion;
  c.boid_tangential = tangential, c.border_fraction = border;
  return c;
}

std::string flock_of(Classification c, const ClassifyThresholds& th = {}) {
  label_flock(c, th);
  EXPECT_EQ(c.flock == "unclassified", !c.reason.empty()) << c.flock << ": " << c.reason;
  return c.flock;
}

TEST(Classify, EachFlockLabelHasItsOwnRule) {
  // The numbers of docs/classification.md: a gas, the gas that turns at d_align = 0.01, a
  // circulating flock of Fig. 1(d), one that sloshes while it circulates (i = 9), a bullet at
  // Table I, the near-bullets of Fig. 2 (dispersion just above 0.1), and the aligned flocks of
  // the heavy loops that sweep across the loop.
  EXPECT_EQ(flock_of(means(0.035, 0.989, 0.078, 0.126)), "gas");
  EXPECT_EQ(flock_of(means(0.028, 0.953, -0.428, 0.164)), "gas");
  EXPECT_EQ(flock_of(means(0.067, 0.901, -0.814, 0.532)), "circulating");
  EXPECT_EQ(flock_of(means(0.49, 0.674, -0.594, 0.298)), "circulating");
  EXPECT_EQ(flock_of(means(0.750, 0.072, 0.056, 0.344)), "bullet");
  EXPECT_EQ(flock_of(means(0.75, 0.104, 0.02, 0.3)), "bullet");
  EXPECT_EQ(flock_of(means(0.57, 0.40, 0.15, 0.35)), "sloshing");
  EXPECT_EQ(flock_of(means(0.62, 0.39, -0.31, 0.44)), "sloshing");
}

// The window means labelled, which must leave the flock unclassified.
Classification unclassified_flock(Classification c, const ClassifyThresholds& th = {}) {
  label_flock(c, th);
  EXPECT_EQ(c.flock, "unclassified");
  EXPECT_FALSE(c.reason.empty());
  return c;
}

TEST(Classify, TheAlignedFlocksOnceCalledGasAreNot) {
  // The four runs of Fig. 2 that the rule "neither bullet nor circulating is gas" called gas
  // (docs/reproduction.md, polarization and dispersion of each): d_repel = 0.4 at d_align = 3.3,
  // 800 boids at d_align = 1.3 (jammed, just above the old bullet_dispersion of 0.1), and mass
  // ratio 18 and 32 at d_align = 1.44 (aligned, sweeping across the loop).
  EXPECT_EQ(flock_of(means(0.75, 0.104, 0.03, 0.3)), "bullet");
  EXPECT_EQ(flock_of(means(0.75, 0.117, 0.03, 0.3)), "bullet");
  EXPECT_EQ(flock_of(means(0.57, 0.40, 0.15, 0.35)), "sloshing");
  EXPECT_EQ(flock_of(means(0.59, 0.41, 0.15, 0.35)), "sloshing");
}

TEST(Classify, AFlockThatFitsNoRuleIsUnclassifiedWithTheNumbers) {
  // Half aligned, not jammed, not turning: too polarized for a gas, too little for sloshing.
  const Classification c = unclassified_flock(means(0.4, 0.6, 0.1, 0.2));
  EXPECT_NE(c.reason.find("no flock rule fits"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("polarization 0.4 (gas < 0.3"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("dispersion 0.6 (bullet < 0.2)"), std::string::npos) << c.reason;
  // A jammed flock too slow for a bullet, and a slow aligned flock at the loop.
  unclassified_flock(means(0.35, 0.05, 0.0, 0.3));
  unclassified_flock(means(0.45, 0.5, 0.3, 0.4));
}

TEST(Classify, AFlockThatFitsTwoRulesIsUnclassifiedAndNamesBoth) {
  // Jammed and aligned, and turning faster still along the loop: bullet and circulating.
  const Classification c = unclassified_flock(means(0.8, 0.05, 0.9, 0.5));
  EXPECT_NE(c.reason.find("several flock rules fit (circulating and bullet)"), std::string::npos)
      << c.reason;
  EXPECT_NE(c.reason.find("|boid_tangential| 0.9"), std::string::npos) << c.reason;
  // Thresholds that overlap make gas and sloshing meet.
  ClassifyThresholds th;
  th.gas_polarization = 0.7;
  unclassified_flock(means(0.6, 0.4, 0.1, 0.2), th);
}

TEST(Classify, AnotherAnalysisCanRejectARun) {
  Classification c = classify(run(round_shape, circulate_forward));
  ASSERT_EQ(c.flock, "circulating");
  mark_unclassified(c, "the loop crosses itself");
  EXPECT_EQ(c.flock, "unclassified");
  EXPECT_EQ(c.boundary, "unclassified");
  EXPECT_EQ(c.reason, "the loop crosses itself");
  EXPECT_GT(c.boid_tangential, 0.8);  // the numbers stay
  mark_unclassified(c, "second");
  EXPECT_EQ(c.reason, "the loop crosses itself; second");
}

TEST(Classify, HalfAlignedSweepingFlockSloshes) {
  // Every boid moves along +y but a third of them in random directions: aligned, not jammed.
  const auto sweep = [](State& s) {
    testing::random_directions(s, 5);
    for (int i = 0; i < s.n_boids(); i += 3) s.vx[i] = 0, s.vy[i] = 1;
    for (int i = 1; i < s.n_boids(); i += 3) s.vx[i] = 0, s.vy[i] = 1;
  };
  const Classification c = classify(run(round_shape, sweep));
  EXPECT_EQ(c.flock, "sloshing") << c.reason;
  EXPECT_GT(c.polarization, 0.5);
  EXPECT_GT(c.dispersion, 0.2);
}

TEST(Classify, WindowOfTakesTheLastStretch) {
  const std::vector<ClassifySample> all = run(round_shape, rotate, 30);
  const auto w = window_of(all);
  ASSERT_EQ(w.size(), 21u);
  EXPECT_EQ(w.front().t, 20.0);
  EXPECT_EQ(w.back().t, 30.0);
  EXPECT_EQ(window_of(all, 100).size(), all.size());
  EXPECT_EQ(window_of(all, 0).size(), 1u);
  EXPECT_TRUE(window_of(std::span<const ClassifySample>{}).empty());
}

}  // namespace
}  // namespace boidloop
