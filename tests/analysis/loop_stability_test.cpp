#include "analysis/loop_stability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/linear_theory.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"

namespace boidloop::theory {
namespace {

constexpr double kPi = std::numbers::pi;

// A long loop (R = 10^4) of fine nodes (Delta s = 5e-5) at fixed k: the flat, continuum limit.
Ring flat_ring(double tension) {
  Ring r;
  r.radius = 1e4;
  r.n_nodes = 1256637061;  // 2 pi R / 5e-5
  r.delta_s = 2 * kPi * r.radius / r.n_nodes;
  r.m_node = 1.59155 * r.spacing();
  r.k_s = 1e4;
  r.alpha_bend = 1e-3;
  r.tension = tension;
  r.pressure = tension / r.radius;
  return r;
}

// omega with c ~ e^{-i omega t} from a root e^{lambda t}: omega = i lambda (Im omega: growth).
cd omega_of(const Root& r) {
  return cd(0, 1) * r.lambda;
}

TEST(LoopStability, FlatLimitIsEqs22_24_29) {
  const double k = 20, tension = 0.159155, mu = 1.59155;
  const Ring ring = flat_ring(tension);
  const int m = static_cast<int>(std::lround(k * ring.radius));
  for (const auto& [beta, delta] : {std::pair{0.0, 0.0}, {0.8, 0.0}, {0.8, 0.1}, {0.0, 0.3}}) {
    const ModeRoots roots = ring_modes(ring, m, {.beta = beta, .delta = delta, .tension = tension});
    // Eq. (29), for waves e^{i(kx - omega t)} (in which Im omega > 0 grows, as Eq. 30 has it).
    const cd rhs = (1e-3 * k * k * k * k + tension * k * k * cd(1 - beta, delta)) / mu;
    const cd expected = std::sqrt(rhs);
    EXPECT_LT(std::abs(omega_of(roots.bend_ccw) - expected), 1e-6 * std::abs(expected))
        << beta << " " << delta << ": " << omega_of(roots.bend_ccw);
    EXPECT_LT(std::abs(omega_of(roots.bend_cw) + std::conj(expected)), 1e-6 * std::abs(expected));
    if (delta > 0) {
      EXPECT_GT(roots.bend_ccw.growth(), 0);
      EXPECT_GT(roots.bend_cw.growth(), 0);
    }
  }
}

TEST(LoopStability, Eq30IsTheSmallLagLimit) {
  const double k = 20, tension = 0.159155, mu = 1.59155, delta = 1e-3;
  const ModeRoots roots =
      ring_modes(flat_ring(tension), 200000, {.delta = delta, .tension = tension});
  const double omega = roots.bend_ccw.omega();
  EXPECT_NEAR(roots.bend_ccw.growth(), delta * tension * k * k / (2 * mu * omega),
              1e-3 * delta * tension * k * k / (2 * mu * omega));
}

TEST(LoopStability, TheBendingBranchIsRadialAndTheSpringBranchTangential) {
  const ModeRoots roots = ring_modes(free_ring(Params{}), 10);
  EXPECT_GT(std::abs(roots.bend_ccw.shape[0]), 0.99);
  EXPECT_GT(std::abs(roots.spring_ccw.shape[1]), 0.99);
  EXPECT_GT(roots.spring_ccw.omega(), 10 * roots.bend_ccw.omega());
  EXPECT_LT(roots.bend_cw.omega(), 0);
  // Damping: each root decays at gamma_damp / 2 (mass-proportional damping).
  EXPECT_NEAR(roots.bend_ccw.growth(), -0.05, 1e-12);
  EXPECT_NEAR(roots.spring_cw.growth(), -0.05, 1e-12);
}

TEST(LoopStability, TheFreeRingIsInEquilibriumUnderCompression) {
  const Params p;
  const Ring ring = free_ring(p);
  EXPECT_LT(ring.tension, 0);
  EXPECT_NEAR(ring.radius, 1, 1e-4);
  EXPECT_EQ(ring.pressure, 0);
  // The ring with the same tension needs no pressure to hold it.
  const Ring same = ring_with_tension(p, ring.tension);
  EXPECT_NEAR(same.radius, ring.radius, 1e-12);
  EXPECT_NEAR(same.pressure, 0, 1e-9);
  // The uniform expansion m = 0 is stable.
  EXPECT_LT(ring_modes(ring, 0).bend_ccw.growth(), 0);
}

TEST(LoopStability, ARefinedLoopApproachesTheContinuumRing) {
  const Params p;
  Ring ring = ring_with_tension(p, tension(p));
  ring.gamma_damp = 0;
  const Ring fine = refined(ring, 64), finer = refined(ring, 128);
  EXPECT_EQ(fine.n_nodes, 64 * p.n_nodes);
  EXPECT_NEAR(fine.line_density(), ring.line_density(), 1e-12);
  EXPECT_NEAR(fine.radius, ring.radius, 1e-3);
  // The ring's curvature at m = 2, the stencil's discreteness at m = 38 (k Delta s = 1.6).
  const double w22 = std::sqrt(theory::omega2(p, 38.0));
  const double w_fine = ring_modes(fine, 38).bend_ccw.omega();
  EXPECT_NEAR(w_fine / w22, 1.0, 2e-3);
  EXPECT_NEAR(ring_modes(finer, 2).bend_ccw.omega() / ring_modes(fine, 2).bend_ccw.omega(), 1.0,
              1e-5);
  EXPECT_LT(ring_modes(ring, 38).bend_ccw.omega(), 0.85 * w_fine);
}

TEST(LoopStability, TheEulerMapApproachesContinuousTime) {
  const Ring ring = free_ring(Params{});
  const ModeRoots c = ring_modes(ring, 10);
  for (double dt : {1e-3, 5e-4}) {
    const ModeRoots d = euler_map_modes(ring, 10, dt);
    const double w = c.spring_ccw.omega();
    EXPECT_LT(std::abs(d.spring_ccw.lambda - c.spring_ccw.lambda), 0.1 * w * (w * dt) * (w * dt));
  }
}

// The boid-free loop in the simulation: one boid at rest at the centre (its align force is zero
// and no node comes within 3 d_interact of it), the nodes on the free ring's circle with a small
// mode-m wave of one branch (shape and velocity of the map's eigenvector). Its projection onto
// the branch turns and decays at the map's lambda.
Params one_boid() {
  Params p;
  p.n_boids = 1;
  return p;
}

cd simulated_lambda(int m, bool spring, int steps) {
  const Params p = one_boid();
  const Ring ring = free_ring(p);
  const ModeRoots map = euler_map_modes(ring, m, p.dt);
  const Root& root = spring ? map.spring_ccw : map.bend_ccw;
  const Root& other = spring ? map.bend_ccw : map.spring_ccw;
  const cd z = std::exp(root.lambda * p.dt), vel = (z - 1.0) / (p.dt * z);
  State s;
  s.resize(1, p.n_nodes);
  s.x[0] = s.y[0] = s.vx[0] = s.vy[0] = 0;
  const double eps = 1e-7;
  for (int j = 0; j < p.n_nodes; ++j) {
    const double th = 2 * kPi * j / p.n_nodes, c = std::cos(th), sn = std::sin(th);
    const cd e = eps * std::polar(1.0, m * th);
    const cd a = root.shape[0] * e, b = root.shape[1] * e;
    s.nx[j] = ring.radius * c + (a * c - b * sn).real();
    s.ny[j] = ring.radius * sn + (a * sn + b * c).real();
    s.ux[j] = (vel * (a * c - b * sn)).real();
    s.uy[j] = (vel * (a * sn + b * c)).real();
  }
  // The branch's amplitude: (a, b) = q e_root + r e_other, solved for q.
  auto amplitude = [&](const State& st) {
    cd a = 0, b = 0;
    for (int j = 0; j < p.n_nodes; ++j) {
      const double th = 2 * kPi * j / p.n_nodes, c = std::cos(th), sn = std::sin(th);
      const double dx = st.nx[j] - ring.radius * c, dy = st.ny[j] - ring.radius * sn;
      const cd e = std::polar(2.0 / p.n_nodes, -m * th);
      a += (dx * c + dy * sn) * e;
      b += (-dx * sn + dy * c) * e;
    }
    const cd det = root.shape[0] * other.shape[1] - root.shape[1] * other.shape[0];
    return (a * other.shape[1] - b * other.shape[0]) / det;
  };
  Simulation sim(p, s);
  cd log_sum = 0, q = amplitude(sim.state());
  for (int n = 0; n < steps; ++n) {
    sim.step();
    const cd next = amplitude(sim.state());
    log_sum += std::log(next / q);
    q = next;
  }
  return log_sum / (steps * p.dt);
}

TEST(LoopStability, TheBoidFreeLoopMovesAtTheMapsFrequency) {
  const Params p = one_boid();
  const Ring ring = free_ring(p);
  for (int m : {2, 5, 10, 20})
    for (bool spring : {false, true}) {
      const ModeRoots map = euler_map_modes(ring, m, p.dt);
      const cd expected = spring ? map.spring_ccw.lambda : map.bend_ccw.lambda;
      const cd measured = simulated_lambda(m, spring, spring ? 400 : 2000);
      EXPECT_LT(std::abs(measured - expected), 1e-3 * std::abs(expected))
          << "m = " << m << (spring ? " spring " : " bending ") << measured << " vs " << expected;
    }
}

}  // namespace
}  // namespace boidloop::theory
