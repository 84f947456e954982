#include "core/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace boidloop {

namespace {

// Bytes per boid: the state and its initial-order view (8 doubles), the forces (2), the grid's
// copies in cell order (positions twice, velocities, ids, sort keys and cells) and the pair
// sums (4 doubles), with room for the vectors' spare capacity.
constexpr double kBytesPerBoid = 400;
constexpr double kBytesPerNode = 200;  // state, view, forces and the node grid
constexpr double kBytesPerPair = 20;   // partner index, r^2 and force / r
// A sample: step, time, 14 observables and, per mode m = 0..40, an amplitude and a phase; kept
// twice at the end (the series and the checkpoint's copy) with its row of timeseries.csv.
constexpr double kBytesPerSample = 2 * (8 * (18 + 2 * 41)) + 300;
// Boids pack up to this many times the mean density (a jammed bullet against the loop).
constexpr double kCrowding = 4;

}  // namespace

MemoryEstimate estimate_memory(const Params& p) {
  MemoryEstimate e;
  const double nb = p.n_boids, nn = p.n_nodes;
  e.particles = nb * kBytesPerBoid + nn * kBytesPerNode;
  // The boids fill a disc of radius R: a boid has about nb (c/R)^2 neighbours within c (all of
  // them when c >= R), each pair listed once.
  const double c = std::max(p.d_align, 2 * p.d_repel);
  const double neighbours = std::min(nb, kCrowding * nb * c * c);
  const double node_neighbours = std::min(nb, kCrowding * nb * 9 * p.d_interact * p.d_interact);
  e.pairs = kBytesPerPair * (0.5 * nb * neighbours + nn * node_neighbours);
  // Cohesion lists every pair within d_cohere once more, in one list.
  if (p.alpha_cohere > 0)
    e.pairs += kBytesPerPair * 0.5 * nb * std::min(nb, kCrowding * nb * p.d_cohere * p.d_cohere);
  const double steps = std::round(p.t_max / p.dt);
  // A sample at every multiple of sample_every and at every trajectory frame.
  const double n = steps / p.sample_every + (p.gsd_every > 0 ? steps / p.gsd_every : 0) + 2;
  e.n_samples = static_cast<std::int64_t>(std::min(n, 9e18));
  e.samples = kBytesPerSample * static_cast<double>(e.n_samples);
  return e;
}

std::string format_bytes(double bytes) {
  static constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) bytes /= 1024, ++u;
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, kUnits[u]);
  return text;
}

}  // namespace boidloop
