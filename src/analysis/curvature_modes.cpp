#include "analysis/curvature_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace boidloop {

namespace {

constexpr double kPi = std::numbers::pi;

// The turning angle at each node: the change of direction from the segment that ends there to
// the one that starts there, in [-pi, pi].
std::vector<double> turning_angles(const State& s) {
  const int n = s.n_nodes();
  std::vector<double> turn(n);
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n, next = (i + 1) % n;
    const double in = std::atan2(s.ny[i] - s.ny[prev], s.nx[i] - s.nx[prev]);
    const double out = std::atan2(s.ny[next] - s.ny[i], s.nx[next] - s.nx[i]);
    turn[i] = std::remainder(out - in, 2 * kPi);
  }
  return turn;
}

}  // namespace

CurvatureMode dominant_curvature_mode(const State& s, int k_min, int k_max) {
  const int n = s.n_nodes();
  CurvatureMode best;
  if (n < 3) return best;
  const std::vector<double> turn = turning_angles(s);
  // A closed loop turns by 2 pi in all, so the mean turning angle is 2 pi / n: the contrast is
  // relative to it, whatever the sense in which the nodes run.
  const double mean = 2 * kPi / n;
  const int k_top = std::min(k_max, n / 2);
  for (int k = std::max(k_min, 1); k <= k_top; ++k) {
    double re = 0, im = 0;
    for (int i = 0; i < n; ++i) {
      const double phase = 2 * kPi * k * i / n;
      re += turn[i] * std::cos(phase);
      im += turn[i] * std::sin(phase);
    }
    const double contrast = 2 * std::hypot(re, im) / n / mean;
    if (contrast > best.contrast) best = {k, contrast};
  }
  return best;
}

}  // namespace boidloop
