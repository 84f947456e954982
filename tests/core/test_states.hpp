#pragma once
// Constructed states shared by the core tests.

#include <cmath>
#include <numbers>

#include "core/model.hpp"
#include "core/rng.hpp"
#include "core/state.hpp"

namespace boidloop::testing {

/// A ring of radius R centred at (cx, cy) with random boids inside (uniform in the square of side
/// 2 * 0.95 R / sqrt(2)) and random velocities of size <= 1; nodes jittered radially by `jitter`.
inline State random_state(int n_boids, int n_nodes, std::uint64_t seed, double jitter = 0.01,
                          double cx = 0, double cy = 0) {
  State s;
  s.resize(n_boids, n_nodes);
  const double half = 0.95 / std::sqrt(2.0);
  for (int i = 0; i < n_boids; ++i) {
    s.x[i] = cx + half * (2 * rng::uniform(seed, i, 0) - 1);
    s.y[i] = cy + half * (2 * rng::uniform(seed, i, 1) - 1);
    s.vx[i] = 2 * rng::uniform(seed, i, 2) - 1;
    s.vy[i] = 2 * rng::uniform(seed, i, 3) - 1;
  }
  for (int k = 0; k < n_nodes; ++k) {
    const double th = 2 * std::numbers::pi * k / n_nodes;
    const double r = 1 + jitter * (2 * rng::uniform(seed, 1000000 + k, 0) - 1);
    s.nx[k] = cx + r * std::cos(th);
    s.ny[k] = cy + r * std::sin(th);
    s.ux[k] = 0.1 * (2 * rng::uniform(seed, 1000000 + k, 1) - 1);
    s.uy[k] = 0.1 * (2 * rng::uniform(seed, 1000000 + k, 2) - 1);
  }
  return s;
}

/// Relative difference |a - b| / max(|a|, |b|, floor).
inline double rel(double a, double b, double floor = 1e-300) {
  const double m = std::max({std::fabs(a), std::fabs(b), floor});
  return std::fabs(a - b) / m;
}

}  // namespace boidloop::testing
