#pragma once
// Constructed states with known observables, shared by the analysis tests.

#include <cmath>
#include <functional>
#include <numbers>

#include "core/rng.hpp"
#include "core/state.hpp"

namespace boidloop::testing {

inline constexpr double pi = std::numbers::pi;

/// Nodes at equal angles theta_k = 2 pi k / n + turn about (cx, cy), at radius r(theta_k - turn),
/// at rest. Boids are left as they are.
inline void set_ring(State& s, int n_nodes, const std::function<double(double)>& r, double cx = 0,
                     double cy = 0, double turn = 0) {
  s.nx.assign(n_nodes, 0), s.ny.assign(n_nodes, 0), s.ux.assign(n_nodes, 0),
      s.uy.assign(n_nodes, 0);
  for (int k = 0; k < n_nodes; ++k) {
    const double base = 2 * pi * k / n_nodes;
    const double th = base + turn;
    s.nx[k] = cx + r(base) * std::cos(th);
    s.ny[k] = cy + r(base) * std::sin(th);
  }
}

/// The circle of radius `radius` with `n_nodes` nodes.
inline State circle(int n_nodes = 150, double radius = 1.0, double cx = 0, double cy = 0) {
  State s;
  set_ring(
      s, n_nodes, [radius](double) { return radius; }, cx, cy);
  return s;
}

/// `n` boids uniform in the disc of radius `r_max` about (cx, cy), at rest.
inline void place_boids_in_disc(State& s, int n, double r_max, std::uint64_t seed, double cx = 0,
                                double cy = 0) {
  s.x.assign(n, 0), s.y.assign(n, 0), s.vx.assign(n, 0), s.vy.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const double r = r_max * std::sqrt(rng::uniform(seed, i, 0));
    const double th = 2 * pi * rng::uniform(seed, i, 1);
    s.x[i] = cx + r * std::cos(th);
    s.y[i] = cy + r * std::sin(th);
  }
}

/// A standard normal number from two uniform draws (Box-Muller).
inline double gaussian(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const double u1 = 1.0 - rng::uniform(seed, stream, 2 * counter);  // in (0, 1]
  const double u2 = rng::uniform(seed, stream, 2 * counter + 1);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
}

/// Rigid rotation at angular velocity omega about (cx, cy): v = omega z x (x - c).
inline void rotate_boids(State& s, double omega, double cx = 0, double cy = 0) {
  for (int i = 0; i < s.n_boids(); ++i) {
    s.vx[i] = -omega * (s.y[i] - cy);
    s.vy[i] = omega * (s.x[i] - cx);
  }
}

/// Every boid at velocity (vx, vy).
inline void translate_boids(State& s, double vx, double vy) {
  for (int i = 0; i < s.n_boids(); ++i) s.vx[i] = vx, s.vy[i] = vy;
}

/// Unit speed in uniformly random directions.
inline void random_directions(State& s, std::uint64_t seed) {
  for (int i = 0; i < s.n_boids(); ++i) {
    const double th = 2 * pi * rng::uniform(seed, 500000 + i, 0);
    s.vx[i] = std::cos(th), s.vy[i] = std::sin(th);
  }
}

}  // namespace boidloop::testing
