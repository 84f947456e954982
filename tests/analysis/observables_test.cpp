#include "analysis/observables.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis_test_states.hpp"
#include "core/model.hpp"

namespace boidloop {
namespace {

using testing::pi;

State disc_of_boids(int n_boids, std::uint64_t seed) {
  State s = testing::circle(150);
  testing::place_boids_in_disc(s, n_boids, 0.9, seed);
  return s;
}

TEST(Observables, RigidRotation) {
  for (double omega : {0.7, -1.3}) {
    State s = disc_of_boids(2000, 3);
    testing::rotate_boids(s, omega);
    double mean_r = 0;
    for (int i = 0; i < s.n_boids(); ++i) mean_r += std::hypot(s.x[i], s.y[i]);
    mean_r /= s.n_boids();
    const Observables o = observe(s);
    EXPECT_EQ(o.rotation, omega > 0 ? 1 : -1);
    EXPECT_NEAR(o.boid_tangential, omega * mean_r, 1e-12);
    EXPECT_NEAR(o.angular_momentum, omega > 0 ? 1.0 : -1.0, 1e-12);
    EXPECT_LT(o.polarization, 0.05);  // |omega| times the boids' centroid offset
    EXPECT_NEAR(o.node_tangential, 0.0, 1e-15);
    EXPECT_EQ(o.escaped, 0);
  }
}

TEST(Observables, UniformTranslation) {
  State s = disc_of_boids(500, 4);
  testing::translate_boids(s, 0.6, -0.8);
  const Observables o = observe(s);
  EXPECT_NEAR(o.polarization, 1.0, 1e-12);
  EXPECT_NEAR(o.mean_speed, 1.0, 1e-12);
  EXPECT_NEAR(o.dispersion, 0.0, 1e-12);
  EXPECT_LT(std::fabs(o.angular_momentum), 0.1);
}

TEST(Observables, RandomIsotropicVelocities) {
  const int n = 10000;
  State s = disc_of_boids(n, 5);
  testing::random_directions(s, 6);
  const Observables o = observe(s);
  EXPECT_LT(o.polarization, 3 / std::sqrt(double(n)));
  EXPECT_NEAR(o.dispersion, std::sqrt(1 - o.polarization * o.polarization), 1e-9);
  EXPECT_LT(std::fabs(o.boid_tangential), 3 / std::sqrt(double(n)));
  EXPECT_LT(std::fabs(o.angular_momentum), 3 / std::sqrt(double(n)));
}

// A loop that translates at U and turns rigidly at omega about its centroid: the centroid moves
// at U and every node's angular velocity about it is omega.
TEST(Observables, CentroidVelocityAndSpinOfATurningDriftingLoop) {
  State s = testing::circle(150, 0.8, 0.3, -0.2);
  const double ux = 0.25, uy = -0.1, omega = 0.7;
  for (int k = 0; k < s.n_nodes(); ++k) {
    s.ux[k] = ux - omega * (s.ny[k] + 0.2);
    s.uy[k] = uy + omega * (s.nx[k] - 0.3);
  }
  const Observables o = observe(s);
  EXPECT_NEAR(o.centroid_vx, ux, 1e-14);
  EXPECT_NEAR(o.centroid_vy, uy, 1e-14);
  EXPECT_NEAR(o.node_spin, omega, 1e-12);
  EXPECT_EQ(o.loop_crossed, 0);
}

TEST(Observables, AFigureEightLoopHasCrossedItself) {
  State s = testing::circle(151);
  for (int k = 0; k < s.n_nodes(); ++k) s.ny[k] = s.nx[k] * s.ny[k];  // (cos t, sin(2t)/2)
  EXPECT_EQ(observe(s).loop_crossed, 1);
}

TEST(Observables, ZeroMotionHasNoRotation) {
  const Observables o = observe(disc_of_boids(100, 7));
  EXPECT_EQ(o.rotation, 0);
  EXPECT_EQ(o.angular_momentum, 0.0);
  EXPECT_EQ(o.dispersion, 0.0);
}

TEST(Observables, TranslatedStateGivesTheSameNumbers) {
  State a = disc_of_boids(300, 8);
  testing::rotate_boids(a, 0.9);
  State b = a;
  for (auto& v : b.x) v += 3.25;
  for (auto& v : b.nx) v += 3.25;
  for (auto& v : b.y) v -= 1.5;
  for (auto& v : b.ny) v -= 1.5;
  const Observables oa = observe(a), ob = observe(b);
  EXPECT_NEAR(oa.boid_tangential, ob.boid_tangential, 1e-12);
  EXPECT_NEAR(oa.angular_momentum, ob.angular_momentum, 1e-12);
  EXPECT_NEAR(oa.area, ob.area, 1e-9);
  EXPECT_NEAR(oa.perimeter, ob.perimeter, 1e-12);
  EXPECT_NEAR(oa.border_fraction, ob.border_fraction, 1e-15);
  EXPECT_NEAR(oa.max_spring_strain, ob.max_spring_strain, 1e-9);
}

TEST(Observables, RatiosOfAPolygonalCircle) {
  const int n = 150;
  const Observables o = observe(testing::circle(n));
  EXPECT_NEAR(o.area_ratio, n / (2 * pi) * std::sin(2 * pi / n), 1e-12);
  EXPECT_NEAR(o.perimeter_ratio, n / pi * std::sin(pi / n), 1e-12);
  EXPECT_NEAR(o.area_ratio, 1.0, 1e-3);
  EXPECT_NEAR(o.perimeter_ratio, 1.0, 1e-3);
}

TEST(Observables, BorderFractionCountsBoidsNearTheLoop) {
  State s = testing::circle(150);
  const double radii[] = {0.95, 0.97, -0.95, 1.05, 0.5, 0.85};  // -: the far side
  s.x.clear(), s.y.clear();
  for (double r : radii) s.x.push_back(r), s.y.push_back(0.0);
  s.vx.assign(s.x.size(), 0), s.vy.assign(s.x.size(), 0);
  EXPECT_NEAR(distance_to_loop(s, 0.95, 0.0), 0.05 * std::cos(pi / 150), 1e-12);  // to a segment
  EXPECT_NEAR(distance_to_loop(s, 0.0, 0.5), 0.5 - (1 - std::cos(pi / 150)), 1e-12);

  const Observables o = observe(s);  // band 0.1: the first four
  EXPECT_DOUBLE_EQ(o.border_fraction, 4.0 / 6.0);
  EXPECT_EQ(o.escaped, 1);
  EXPECT_DOUBLE_EQ(observe(s, {.band = 0.04}).border_fraction, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(observe(s, {.band = 0.2}).border_fraction, 5.0 / 6.0);
}

TEST(Observables, MaxSpringStrainOfAStretchedRing) {
  const int n = 150;
  const double ds = 2 * pi / n;
  EXPECT_NEAR(observe(testing::circle(n)).max_spring_strain, 1 - std::sin(pi / n) / (pi / n),
              1e-12);  // the chord is a little shorter than the arc
  const State big = testing::circle(n, 1.1);
  EXPECT_NEAR(observe(big).max_spring_strain, std::fabs(2.2 * std::sin(pi / n) - ds) / ds, 1e-12);
  EXPECT_NEAR(observe(big).max_spring_strain, 0.1, 1e-3);

  State one = testing::circle(n);  // push node 0 out: its two springs stretch most
  one.nx[0] += 0.5 * ds;
  const double worst = std::hypot(one.nx[1] - one.nx[0], one.ny[1] - one.ny[0]);
  EXPECT_NEAR(observe(one).max_spring_strain, (worst - ds) / ds, 1e-12);
}

TEST(SwimPressure, BoidJustInsideANodePushesItOutward) {
  const Params p;  // 150 nodes on a circle of radius R
  const Model m = derive(p);
  State s = testing::circle(p.n_nodes);
  const double gap = 0.01;
  s.x = {1 - gap}, s.y = {0.0}, s.vx = {0.0}, s.vy = {0.0};

  const SwimPressure sp = swim_pressure(m, s);
  ASSERT_EQ(static_cast<int>(sp.profile.size()), p.n_nodes);
  const double chord = 2 * std::sin(pi / p.n_nodes);
  const double f0 = p.f_interact * std::exp(-gap / p.d_interact);  // along +x, outward
  EXPECT_NEAR(sp.profile[0], f0 / chord, 1e-9 * f0 / chord);
  EXPECT_GT(sp.profile[1], 0.0);
  EXPECT_NEAR(sp.profile[1], sp.profile[p.n_nodes - 1], 1e-12);
  EXPECT_EQ(sp.profile[p.n_nodes / 2], 0.0);  // out of range

  double total = 0;
  for (double v : sp.profile) total += v * chord;
  EXPECT_NEAR(sp.outward_force, total, 1e-12);
  EXPECT_GT(sp.outward_force, f0);
  EXPECT_NEAR(sp.pressure, sp.outward_force / (p.n_nodes * chord), 1e-12);

  State reversed = s;  // the same loop listed clockwise: the same outward force
  std::reverse(reversed.nx.begin() + 1, reversed.nx.end());
  std::reverse(reversed.ny.begin() + 1, reversed.ny.end());
  const SwimPressure sr = swim_pressure(m, reversed);
  EXPECT_NEAR(sr.profile[0], sp.profile[0], 1e-12);
  EXPECT_NEAR(sr.pressure, sp.pressure, 1e-12);
}

TEST(SwimPressure, NoBoidsNoPressure) {
  const Model m = derive(Params{});
  const SwimPressure sp = swim_pressure(m, testing::circle(150));
  EXPECT_EQ(sp.pressure, 0.0);
  for (double v : sp.profile) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace boidloop
