#include "core/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"

namespace boidloop {
namespace {

State one_of_each() {
  State s;
  s.resize(1, 1);
  s.x = {1}, s.vx = {2}, s.nx = {3}, s.ux = {4};
  return s;
}

TEST(Integrator, SemiImplicitMovesWithTheNewVelocity) {
  Model m = derive(Params{});
  State s = one_of_each();
  Forces f;
  f.reset(1, 1);
  f.bx = {0.5}, f.nx = {-0.25};
  integrate(m, f, s, 1);
  const double vb = 2 + m.dt / m.m_boid * 0.5, vn = 4 + m.dt / m.m_node * -0.25;
  EXPECT_DOUBLE_EQ(s.vx[0], vb);
  EXPECT_DOUBLE_EQ(s.x[0], 1 + m.dt * vb);
  EXPECT_DOUBLE_EQ(s.ux[0], vn);
  EXPECT_DOUBLE_EQ(s.nx[0], 3 + m.dt * vn);
  EXPECT_EQ(s.step, 1);
}

TEST(Integrator, ExplicitEulerMovesWithTheOldVelocity) {
  Model m = derive(Params{});
  m.integrator = Integrator::explicit_euler;
  State s = one_of_each();
  Forces f;
  f.reset(1, 1);
  f.bx = {0.5};
  integrate(m, f, s, 1);
  EXPECT_DOUBLE_EQ(s.x[0], 1 + m.dt * 2);
  EXPECT_DOUBLE_EQ(s.vx[0], 2 + m.dt / m.m_boid * 0.5);
}

TEST(Integrator, SemiImplicitOscillatorIsStableBelowOmegaDtTwoAndNotAbove) {
  // A node on a spring to a fixed point: x'' = -omega^2 x, amplitude bounded iff omega dt < 2.
  for (double omega_dt : {1.9, 2.1}) {
    Model m = derive(Params{});
    State s = one_of_each();
    s.nx = {1}, s.ux = {0};
    const double omega2 = omega_dt * omega_dt / (m.dt * m.dt);
    double amax = 0;
    for (int k = 0; k < 2000; ++k) {
      Forces f;
      f.reset(1, 1);
      f.nx = {-m.m_node * omega2 * s.nx[0]};
      integrate(m, f, s, 1);
      amax = std::max(amax, std::fabs(s.nx[0]));
    }
    if (omega_dt < 2)
      EXPECT_LT(amax, 20.0);
    else
      EXPECT_GT(amax, 1e10);
  }
}

// Noise: one boid, no force, a large sample of steps.
State moving_boids(int n) {
  State s;
  s.resize(n, 1);
  for (int i = 0; i < n; ++i) s.x[i] = i, s.vx[i] = 0.6, s.vy[i] = 0.8;
  return s;
}

// The rotation keeps |v|, and the position moves with the turned velocity (semi-implicit).
TEST(Integrator, RotationalNoiseTurnsVAndKeepsItsSizeAndXMovesWithTheTurnedV) {
  Params p;
  p.noise_rot = 4;
  const Model m = derive(p);
  State s = moving_boids(100);
  Forces f;
  f.reset(100, 1);
  integrate(m, f, s, 1);
  double turned = 0;
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(std::hypot(s.vx[i], s.vy[i]), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(s.x[i], i + m.dt * s.vx[i]);
    EXPECT_DOUBLE_EQ(s.y[i], m.dt * s.vy[i]);
    const double angle = std::atan2(s.vy[i], s.vx[i]) - std::atan2(0.8, 0.6);
    turned += angle * angle;
  }
  // The angle has variance 2 D_r dt = 0.04; 100 draws: within 40% (about 3 standard errors).
  EXPECT_NEAR(turned / 100, 2 * p.noise_rot * p.dt, 0.4 * 2 * p.noise_rot * p.dt);
}

// Explicit Euler: x moves with the old v; the new v, turned, moves the boid in the next step.
TEST(Integrator, ExplicitEulerTurnsTheNewVelocityAfterTheMove) {
  Params p;
  p.noise_rot = 4;
  p.integrator = Integrator::explicit_euler;
  const Model m = derive(p);
  State s = moving_boids(10);
  Forces f;
  f.reset(10, 1);
  integrate(m, f, s, 1);
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(s.x[i], i + m.dt * 0.6);
    EXPECT_DOUBLE_EQ(s.y[i], m.dt * 0.8);
    EXPECT_NE(s.vx[i], 0.6);
    EXPECT_NEAR(std::hypot(s.vx[i], s.vy[i]), 1.0, 1e-15);
  }
}

// A reversal rate far above 1/dt reverses every boid every step (probability 1 - e^{-1000}).
TEST(Integrator, AReversalFlipsTheVelocityBeforeTheMove) {
  Params p;
  p.reverse_rate = 1e6;
  const Model m = derive(p);
  State s = moving_boids(20);
  Forces f;
  f.reset(20, 1);
  integrate(m, f, s, 1);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(s.vx[i], -0.6);
    EXPECT_EQ(s.vy[i], -0.8);
    EXPECT_DOUBLE_EQ(s.x[i], i - m.dt * 0.6);
  }
}

// The model of the defaults with the two kinds of noise.
Model with_noise(double noise_rot, double reverse_rate) {
  Params p;
  p.noise_rot = noise_rot;
  p.reverse_rate = reverse_rate;
  return derive(p);
}

// The draws follow the boid's id, not where it is stored: the boids stored backwards with their
// ids get the same velocities.
TEST(Integrator, TheNoiseOfABoidFollowsItsIdNotItsStorage) {
  const Model m = with_noise(2, 50);
  const int n = 50;
  State a = moving_boids(n), b = moving_boids(n);
  std::vector<int> ids(n);
  for (int k = 0; k < n; ++k) {
    const int i = n - 1 - k;
    ids[k] = i;
    b.x[k] = a.x[i], b.vx[k] = a.vx[i], b.vy[k] = a.vy[i];
  }
  Forces f;
  f.reset(n, 1);
  for (int step = 0; step < 20; ++step) integrate(m, f, a, 1), integrate(m, f, b, 1, ids.data());
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(b.vx[k], a.vx[ids[k]]);
    EXPECT_EQ(b.vy[k], a.vy[ids[k]]);
    EXPECT_EQ(b.x[k], a.x[ids[k]]);
  }
}

// The turn of the boid of id i in step n is sqrt(2 D_r dt) times normal number i of stream
// kRotationStreams + n (docs/model.md, Extensions).
TEST(Integrator, TheTurnOfBoidIIsItsScaleTimesNormalNumberIOfTheStepsStream) {
  Params p;
  p.noise_rot = 3;
  const Model m = derive(p);
  const int n = 21;
  State s = moving_boids(n);
  s.step = 12;
  Forces f;
  f.reset(n, 1);
  integrate(m, f, s, 1);
  for (int i = 0; i < n; ++i) {
    const double expected =
        std::sqrt(2 * p.noise_rot * p.dt) *
        rng::normal(p.seed, rng::kRotationStreams + 12, static_cast<unsigned>(i));
    const double angle = std::atan2(s.vy[i], s.vx[i]) - std::atan2(0.8, 0.6);
    EXPECT_NEAR(angle, expected, 1e-14) << i;
  }
}

// Above kParallelMinItems the turns are drawn in pieces on threads: the same bits as one thread,
// and a scratch kept from step to step gives those of buffers of each call.
TEST(Integrator, TheNoiseIsTheSameOnThreadsAndWithAKeptScratch) {
  const Model m = with_noise(1, 3);
  const int n = 10001;
  State a = moving_boids(n), b = moving_boids(n);
  Forces f;
  f.reset(n, 1);
  NoiseScratch scratch;
  for (int step = 0; step < 3; ++step)
    integrate(m, f, a, 1), integrate(m, f, b, 2, nullptr, &scratch);
  for (int i = 0; i < n; i += 97) {
    EXPECT_EQ(a.vx[i], b.vx[i]) << i;
    EXPECT_EQ(a.vy[i], b.vy[i]) << i;
  }
  EXPECT_EQ(a.vx[n - 1], b.vx[n - 1]);
}

// A different seed or step draws different noise.
TEST(Integrator, TheNoiseDependsOnSeedAndStep) {
  Params p;
  p.noise_rot = 2;
  State a = moving_boids(5), b = moving_boids(5), c = moving_boids(5);
  c.step = 7;
  Forces f;
  f.reset(5, 1);
  integrate(derive(p), f, a, 1);
  integrate(derive(p), f, c, 1);
  p.seed = 2;
  integrate(derive(p), f, b, 1);
  EXPECT_NE(a.vx[0], b.vx[0]);
  EXPECT_NE(a.vx[0], c.vx[0]);
}

}  // namespace
}  // namespace boidloop
