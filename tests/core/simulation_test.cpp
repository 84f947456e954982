#include "core/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/observables.hpp"
#include "core/boundary_forces.hpp"
#include "core/checks.hpp"
#include "core/energy.hpp"
#include "core/initial.hpp"

namespace boidloop {
namespace {

// A ring with one boid resting at its centre: a resting boid with no neighbour feels nothing
// (w = v = 0), so this is the loop alone.
Simulation ring_alone(Params p, const State* start = nullptr, LoopProfile f = {}) {
  p.n_boids = 1;
  State s = start ? *start : initial_state(p);
  for (auto member : {&State::x, &State::y, &State::vx, &State::vy}) (s.*member).resize(1);
  s.x[0] = s.y[0] = s.vx[0] = s.vy[0] = 0;
  return Simulation(p, s, std::move(f));
}

TEST(Simulation, RunTakesRoundedStepCount) {
  EXPECT_EQ(steps_for(50, 0.005), 10000);
  EXPECT_EQ(steps_for(0.3, 0.1), 3);  // 0.3/0.1 = 2.9999999999999996
}

TEST(Simulation, RejectsInvalidParamsAndMismatchedStates) {
  Params p;
  p.d_align = -1;
  EXPECT_THROW(Simulation{p}, std::invalid_argument);
  Params q;
  State s = initial_state(q);
  q.n_boids = 10;
  EXPECT_THROW(Simulation(q, s), std::invalid_argument);
  q = Params{};
  s.x[3] = std::nan("");
  EXPECT_THROW(Simulation(q, s), std::invalid_argument);
}

TEST(Simulation, ALoneBoidRelaxesToV0AtRateAlphaAlign) {
  Params p;
  p.n_boids = 1;
  State s = initial_state(p);
  s.x[0] = s.y[0] = 0;
  s.vx[0] = 0.2, s.vy[0] = 0;
  Simulation sim(p, s);
  sim.advance(200);  // t = 1
  const double gap = 1 - std::hypot(sim.state().vx[0], sim.state().vy[0]);
  const double rate = -std::log(gap / 0.8) / sim.time();
  EXPECT_NEAR(rate, p.alpha_align, 0.01 * p.alpha_align);
  EXPECT_EQ(sim.state().vy[0], 0.0);  // keeps its heading
}

TEST(Simulation, ARingWithoutBoidsStaysAtRestAndCircular) {
  Simulation sim = ring_alone(Params{});
  sim.advance(2000);
  const State& s = sim.state();
  double rmin = 10, rmax = 0, umax = 0;
  for (int k = 0; k < s.n_nodes(); ++k) {
    const double r = std::hypot(s.nx[k], s.ny[k]);
    rmin = std::min(rmin, r), rmax = std::max(rmax, r);
    umax = std::max(umax, std::hypot(s.ux[k], s.uy[k]));
  }
  // The bending pull of Eq. (15) on a circle compresses the springs by ~1e-5 R, uniformly.
  EXPECT_LT(rmax - rmin, 1e-12);
  EXPECT_NEAR(rmax, 1.0, 1e-4);
  EXPECT_LT(umax, 1e-4);
}

// Amplitude of mode m of the radius about the node centroid, signed (cos m theta projection).
double cos_mode(const State& s, int m) {
  double cx, cy;
  node_centroid(s, cx, cy);
  double a = 0, r0 = 0;
  for (int k = 0; k < s.n_nodes(); ++k) r0 += std::hypot(s.nx[k] - cx, s.ny[k] - cy);
  r0 /= s.n_nodes();
  for (int k = 0; k < s.n_nodes(); ++k) {
    const double dx = s.nx[k] - cx, dy = s.ny[k] - cy;
    a += (std::hypot(dx, dy) - r0) * std::cos(m * std::atan2(dy, dx));
  }
  return 2 * a / s.n_nodes();
}

TEST(Simulation, ABendOfModeTenOscillatesAtTheFrequencyOfEqA4) {
  Params p;
  p.gamma_damp = 0;
  const int m = 10;
  const double eps = 1e-3;
  State s = initial_state(p);
  for (int k = 0; k < p.n_nodes; ++k) {
    // Inextensible mode: radial eps cos(m th) with tangential -(eps/m) sin(m th).
    const double th = 2 * std::numbers::pi * k / p.n_nodes;
    const double w = eps * std::cos(m * th), v = -eps / m * std::sin(m * th);
    s.nx[k] = (1 + w) * std::cos(th) - v * std::sin(th);
    s.ny[k] = (1 + w) * std::sin(th) + v * std::cos(th);
  }
  Simulation sim = ring_alone(p, &s);
  std::vector<double> crossings;
  double prev = cos_mode(sim.state(), m);
  while (sim.time() < 12.0) {
    sim.step();
    const double a = cos_mode(sim.state(), m);
    if ((a > 0) != (prev > 0)) crossings.push_back(sim.time() - p.dt * a / (a - prev));
    prev = a;
  }
  ASSERT_GE(crossings.size(), 6u);
  const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double omega = std::numbers::pi / half_period;
  const double mu = derive(p).m_node / derive(p).delta_s;
  const double omega_a4 = std::sqrt(p.alpha_bend / mu) * m * m;  // Eq. (A4), k = m/R
  EXPECT_NEAR(omega / omega_a4, 1.0, 0.05) << "omega " << omega << " vs " << omega_a4;
}

// The loop's energy and the power of its forces, sum_i u_i . F_i.
double loop_energy(const Simulation& sim) {
  return kinetic_energy(sim.model(), sim.state()) + bend_energy(sim.model(), sim.state()) +
         spring_energy(sim.model(), sim.state());
}
double loop_power(const Simulation& sim) {
  const State& s = sim.state();
  Forces f;
  f.reset(s.n_boids(), s.n_nodes());
  add_boundary_forces(sim.model(), s, f, 1);
  double power = 0;
  for (int k = 0; k < s.n_nodes(); ++k) power += s.ux[k] * f.nx[k] + s.uy[k] * f.ny[k];
  return power;
}

TEST(Simulation, AnUndampedLoopSoftOnOneQuarterAndOfVaryingMassKeepsEnergyAndMomentum) {
  // Semi-implicit Euler is symplectic: it conserves H + (dt/2) sum u.F to O(dt^2) instead of H,
  // so H itself stays within dt/2 |sum u.F| of a constant, without drift.
  Params p;
  p.gamma_damp = 0, p.alpha_bend = 1e-2, p.dt = 0.002;
  p.alpha_bend_profile = "1 - 0.9*(s < 0.25)", p.mass_profile = "1 + 0.5*cos(2*pi*s)";
  LoopProfile f;
  for (int k = 0; k < p.n_nodes; ++k) {
    const double s = static_cast<double>(k) / p.n_nodes;
    f.bend.push_back(s < 0.25 ? 0.1 : 1.0);
    f.mass.push_back(1 + 0.5 * std::cos(2 * std::numbers::pi * s));
  }
  State s = initial_state(p);
  for (int k = 0; k < p.n_nodes; ++k) {
    const double th = 2 * std::numbers::pi * k / p.n_nodes;
    const double w = 0.01 * std::cos(3 * th) + 0.003 * std::sin(7 * th);
    s.nx[k] *= 1 + w, s.ny[k] *= 1 + w;
    s.ux[k] = 0.02 + 0.05 * std::sin(5 * th), s.uy[k] = -0.01;  // a drift: momentum to keep
  }
  Simulation sim = ring_alone(p, &s, f);
  ASSERT_TRUE(sim.model().profiled());
  const auto momentum = [&](double& px, double& py) {
    px = py = 0;
    for (int k = 0; k < p.n_nodes; ++k)
      px += sim.model().m_nodes[k] * sim.state().ux[k],
          py += sim.model().m_nodes[k] * sim.state().uy[k];
  };
  double px0, py0;
  momentum(px0, py0);
  const double e0 = loop_energy(sim), h0 = e0 + 0.5 * p.dt * loop_power(sim);
  double worst_e = 0, worst_h = 0, bound = 0;
  for (int n = 0; n < 10000; ++n) {
    sim.step();
    const double e = loop_energy(sim), power = loop_power(sim);
    worst_e = std::max(worst_e, std::fabs(e - e0));
    worst_h = std::max(worst_h, std::fabs(e + 0.5 * p.dt * power - h0));
    bound = std::max(bound, 0.5 * p.dt * std::fabs(power));
  }
  double px, py;
  momentum(px, py);
  EXPECT_LT(std::hypot(px - px0, py - py0), 1e-13 * p.mass_ratio);
  EXPECT_GT(worst_e, 0.0);
  EXPECT_LE(worst_e, 2 * bound + 1e-3 * e0) << "E0 " << e0;
  EXPECT_LE(worst_h, 0.1 * worst_e) << "the modified energy holds better than H";
}

TEST(Simulation, PairForcesConserveMomentumWithDampingAndAlignmentOff) {
  Params p;
  p.alpha_align = 0, p.gamma_damp = 0;
  Simulation sim(p);
  const Model& m = sim.model();
  auto momentum = [&](double& px, double& py) {
    const State& s = sim.state();
    px = py = 0;
    for (int i = 0; i < s.n_boids(); ++i) px += m.m_boid * s.vx[i], py += m.m_boid * s.vy[i];
    for (int k = 0; k < s.n_nodes(); ++k) px += m.m_node * s.ux[k], py += m.m_node * s.uy[k];
  };
  double px0, py0, px1, py1;
  momentum(px0, py0);
  sim.advance(2000);
  momentum(px1, py1);
  EXPECT_LT(std::hypot(px1 - px0, py1 - py0), 1e-13);
}

TEST(Simulation, OneAndTwoThreadsGiveTheSameBitsAfterAThousandSteps) {
  Simulation one{Params{}}, two{Params{}};
  two.set_threads(2);
  one.advance(1000);
  two.advance(1000);
  EXPECT_EQ(one.state(), two.state());
  EXPECT_EQ(hash(one.state()), hash(two.state()));
  // Golden hash: the default run after 1000 steps. It changes only when the physics, the
  // initial conditions or the floating-point order of a force sum change (docs/determinism.md).
  EXPECT_EQ(hash(one.state()), 0x68b36bb830aa5087ULL) << std::hex << hash(one.state());
}

// pair_precision = mixed is another arithmetic with its own golden hash, again the same for any
// thread count.
TEST(Simulation, MixedPairPrecisionHasItsOwnGoldenHashForAnyThreadCount) {
  Params p;
  p.pair_precision = PairPrecision::mixed;
  Simulation one{p}, two{p};
  two.set_threads(2);
  one.advance(1000);
  two.advance(1000);
  EXPECT_EQ(one.state(), two.state());
  EXPECT_NE(hash(one.state()), 0x68b36bb830aa5087ULL);  // not the double path's bits
  EXPECT_EQ(hash(one.state()), 0x6df75c60a504c4a2ULL) << std::hex << hash(one.state());
}

TEST(Simulation, SameSeedSameBits) {
  Params p;
  p.seed = 77;
  Simulation a(p), b(p);
  a.advance(300);
  b.advance(300);
  EXPECT_EQ(a.state(), b.state());
  p.seed = 78;
  Simulation c(p);
  c.advance(300);
  EXPECT_NE(hash(a.state()), hash(c.state()));
}

TEST(Simulation, ADefaultRunOfTenThousandStepsStaysFiniteAndContained) {
  Simulation sim{Params{}};
  sim.set_threads(2);
  sim.advance(steps_for(50, 0.005));
  const Observables o = observe(sim.state());
  EXPECT_EQ(o.escaped, 0);
  EXPECT_NEAR(o.perimeter / (2 * std::numbers::pi), 1.0, 0.02);
  EXPECT_GT(o.mean_speed, 0.5);
}

TEST(Simulation, ExplicitEulerAtTableOneBlowsUpAndTheCheckNamesParticleQuantityAndStep) {
  Params p;
  p.integrator = Integrator::explicit_euler;
  Simulation sim(p);
  try {
    sim.advance(20000);
    FAIL() << "explicit Euler stayed finite";
  } catch (const NonFiniteError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("at step"), std::string::npos) << msg;
    EXPECT_TRUE(msg.rfind("node ", 0) == 0 || msg.rfind("boid ", 0) == 0) << msg;
  }
}

TEST(Simulation, SetParamsAppliesWithoutRestart) {
  Simulation sim{Params{}};
  sim.advance(10);
  Params q = sim.params();
  q.d_align = 0.5;
  sim.set_params(q);
  EXPECT_EQ(sim.model().d_align, 0.5);
  EXPECT_EQ(sim.state().step, 10);
  q.n_boids = 3;
  EXPECT_THROW(sim.set_params(q), std::invalid_argument);
}

// Extensions (docs/model.md, Extensions). Boids that feel nothing but their own propulsion: on a
// lattice of spacing 6, outside the loop, with no repulsion and no node-boid force; within
// t = 2.5 no two come closer than 6 - 2 * 2.5 = 1, beyond every cutoff. Alignment with w = v_i
// only holds the speed at v0.
Params lone_boid_params(int n) {
  Params p;
  p.n_boids = n;
  p.u_repel = 0;
  p.f_interact = 0;
  return p;
}

State lone_boids(const Params& p) {
  State s = initial_state(p);
  const int side = static_cast<int>(std::ceil(std::sqrt(p.n_boids)));
  for (int i = 0; i < p.n_boids; ++i) {
    s.x[i] = 3 + 6.0 * (i % side);
    s.y[i] = 6.0 * (i / side);
    const double theta = 2 * std::numbers::pi * i / p.n_boids;
    s.vx[i] = std::cos(theta), s.vy[i] = std::sin(theta);
  }
  return s;
}

// Rotational diffusion: <cos(theta(t) - theta(0))> = e^{-D_r t}, within 3 standard errors of the
// mean over 2000 boids (Var cos = (1 + e^{-4 D_r t})/2 - e^{-2 D_r t}) at several t for two D_r,
// and the speed stays v0.
TEST(Simulation, RotationalNoiseDecorrelatesTheHeadingAsExpMinusDrT) {
  const int n = 2000;
  for (const double d_r : {0.5, 2.0}) {
    Params p = lone_boid_params(n);
    p.noise_rot = d_r;
    const State s0 = lone_boids(p);
    Simulation sim(p, s0);
    double worst_speed = 0;
    for (const double t : {0.25, 0.5, 1.0, 2.0}) {
      sim.advance(steps_for(t, p.dt) - sim.step_count());
      const State& s = sim.state();
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        const double speed = std::hypot(s.vx[i], s.vy[i]);
        worst_speed = std::max(worst_speed, std::fabs(speed - 1));
        sum += (s.vx[i] * s0.vx[i] + s.vy[i] * s0.vy[i]) / speed;
      }
      const double mean = sum / n, expected = std::exp(-d_r * t);
      const double var = (1 + std::exp(-4 * d_r * t)) / 2 - std::exp(-2 * d_r * t);
      const double se = std::sqrt(var / n);
      std::printf("D_r = %g, t = %g: <cos> = %.4f, e^{-D_r t} = %.4f, standard error %.4f\n", d_r,
                  t, mean, expected, se);
      EXPECT_NEAR(mean, expected, 3 * se) << "D_r " << d_r << ", t " << t;
      EXPECT_GT(std::fabs(mean - 1), 0.05 * (1 - expected)) << "the heading did not move";
    }
    EXPECT_LT(worst_speed, 1e-12) << "D_r " << d_r;
  }
}

// Reversals: over 2000 boids and 500 steps (t = 2.5), the number of steps in which a boid's
// velocity flips is binomial with p = 1 - e^{-rate dt}; the count lies within 3 standard
// deviations.
TEST(Simulation, ReversalsHappenAtTheirRate) {
  const int n = 2000, steps = 500;
  for (const double rate : {1.0, 10.0}) {
    Params p = lone_boid_params(n);
    p.reverse_rate = rate;
    Simulation sim(p, lone_boids(p));
    std::vector<double> vx = sim.state().vx, vy = sim.state().vy;
    long flips = 0;
    for (int k = 0; k < steps; ++k) {
      sim.step();
      const State& s = sim.state();
      for (int i = 0; i < n; ++i) {
        flips += s.vx[i] * vx[i] + s.vy[i] * vy[i] < 0;
        vx[i] = s.vx[i], vy[i] = s.vy[i];
      }
    }
    const double q = 1 - std::exp(-rate * p.dt), trials = static_cast<double>(n) * steps;
    const double expected = trials * q, sd = std::sqrt(trials * q * (1 - q));
    std::printf("rate %g: %ld reversals, expected %.1f +- %.1f\n", rate, flips, expected, sd);
    EXPECT_NEAR(static_cast<double>(flips), expected, 3 * sd) << "rate " << rate;
  }
}

// The noise is drawn by initial index, so the bits do not depend on the thread count (9000 boids:
// the integrator runs on threads from 8192) or on where the Simulation stores each boid.
TEST(Simulation, NoiseGivesTheSameBitsForOneTwoAndFourThreads) {
  Params p = lone_boid_params(9000);
  p.noise_rot = 1;
  p.reverse_rate = 2;
  const State s0 = lone_boids(p);
  std::uint64_t first = 0;
  for (const int threads : {1, 2, 4}) {
    Simulation sim(p, s0);
    sim.set_threads(threads);
    sim.advance(60);
    if (threads == 1) first = hash(sim.state());
    EXPECT_EQ(hash(sim.state()), first) << threads << " threads";
  }
}

// Every extension on at once in the default system (interacting boids, stored in cell order):
// one, two and four threads give the same bits.
TEST(Simulation, AllExtensionsGiveTheSameBitsForAnyThreadCount) {
  Params p;
  p.noise_rot = 0.5;
  p.reverse_rate = 0.2;
  p.align_mode = AlignMode::nematic;
  p.alpha_cohere = 1;
  p.d_cohere = 0.3;
  Simulation one{p}, two{p}, four{p};
  two.set_threads(2), four.set_threads(4);
  one.advance(300), two.advance(300), four.advance(300);
  EXPECT_EQ(one.state(), two.state());
  EXPECT_EQ(one.state(), four.state());
  Simulation off{Params{}};
  off.advance(300);
  EXPECT_NE(hash(one.state()), hash(off.state()));
}

// A restart from the state at step k (a new Simulation with the same params, boids in initial
// order, step count k) continues with the bits of the uninterrupted run: the draws depend on
// (seed, step, initial index) only.
TEST(Simulation, ARestartWithNoiseGivesTheBitsOfTheUninterruptedRun) {
  Params p;
  p.noise_rot = 1;
  p.reverse_rate = 0.5;
  Simulation whole{p};
  whole.advance(400);
  Simulation first{p};
  first.advance(150);
  Simulation rest(p, first.state());
  EXPECT_EQ(rest.step_count(), 150);
  rest.advance(250);
  EXPECT_EQ(rest.state(), whole.state());
  EXPECT_EQ(hash(rest.state()), hash(whole.state()));
}

// Golden hash with rotational noise on (the default config with noise_rot = 0.5, 1000 steps):
// the draws, the portable normal and the rotation on every platform (the browser test checks the
// same value).
TEST(Simulation, RotationalNoiseHasItsOwnGoldenHashForAnyThreadCount) {
  Params p;
  p.noise_rot = 0.5;
  Simulation one{p}, two{p};
  two.set_threads(2);
  one.advance(1000);
  two.advance(1000);
  EXPECT_EQ(one.state(), two.state());
  EXPECT_NE(hash(one.state()), 0x68b36bb830aa5087ULL);
  EXPECT_EQ(hash(one.state()), 0x51ac0ca19348eeefULL) << std::hex << hash(one.state());
}

// Nematic alignment in motion: two boids meeting head on in parallel lanes 0.1 apart (inside
// d_align, no repulsion, far from the loop). Polar: each steers towards the other's velocity, so
// both turn away from their headings. Nematic: each counts the other with -v_j = its own
// velocity, so w_hat = v_hat and they pass each other untouched.
TEST(Simulation, NematicBoidsMeetingHeadOnPassWherePolarOnesTurn) {
  for (const AlignMode mode : {AlignMode::polar, AlignMode::nematic}) {
    Params p = lone_boid_params(2);
    p.align_mode = mode;
    State s = initial_state(p);
    s.x = {3.0, 3.4}, s.y = {0.0, 0.1}, s.vx = {1.0, -1.0}, s.vy = {0.0, 0.0};
    Simulation sim(p, s);
    sim.advance(160);  // t = 0.8: they meet at t = 0.2 and stay within d_align until t = 0.37
    const State& e = sim.state();
    if (mode == AlignMode::nematic) {
      EXPECT_EQ(e.vx[0], 1.0);
      EXPECT_EQ(e.vy[0], 0.0);
      EXPECT_EQ(e.vx[1], -1.0);
      EXPECT_EQ(e.vy[1], 0.0);
    } else {
      EXPECT_LT(e.vx[0], 0.9);
      EXPECT_GT(e.vx[1], -0.9);
    }
  }
}

}  // namespace
}  // namespace boidloop
