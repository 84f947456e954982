#include "analysis/loop_corrugation.hpp"

#include <cmath>
#include <stdexcept>

namespace boidloop {

std::vector<double> corrugation_by_arc(const State& s, int bins, int half_window) {
  const int n = s.n_nodes();
  if (bins < 1 || bins > n || half_window < 1 || 2 * half_window >= n)
    throw std::invalid_argument(
        "corrugation_by_arc: bins in [1, N_nodes] and half_window in "
        "[1, N_nodes/2) needed");
  double cx = 0, cy = 0;
  node_centroid(s, cx, cy);
  std::vector<double> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r[i] = std::hypot(s.nx[i] - cx, s.ny[i] - cy);
  // The running mean, kept as a sum that moves one node at a time around the closed loop.
  const int w = 2 * half_window + 1;
  double sum = 0;
  for (int k = -half_window; k <= half_window; ++k) sum += r[(k + n) % n];
  std::vector<double> sq(static_cast<std::size_t>(bins), 0.0);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (int i = 0; i < n; ++i) {
    const double d = r[i] - sum / w;
    const int b = static_cast<int>(static_cast<long long>(bins) * i / n);
    sq[b] += d * d;
    ++count[b];
    sum += r[(i + half_window + 1) % n] - r[(i - half_window + n) % n];
  }
  for (int b = 0; b < bins; ++b) sq[b] = std::sqrt(sq[b] / count[b]);
  return sq;
}

}  // namespace boidloop
