#include "analysis/observables.hpp"

#include <cmath>

#include "core/containment.hpp"

namespace boidloop {

void node_centroid(const State& s, double& cx, double& cy) {
  cx = cy = 0;
  for (int i = 0; i < s.n_nodes(); ++i) cx += s.nx[i], cy += s.ny[i];
  cx /= s.n_nodes();
  cy /= s.n_nodes();
}

namespace {
// Mean of v . theta_hat about (cx, cy); a particle exactly at the centre has no direction.
double mean_tangential(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& vx, const std::vector<double>& vy, double cx,
                       double cy) {
  if (x.empty()) return 0;
  double t = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - cx, dy = y[i] - cy;
    const double r = std::hypot(dx, dy);
    if (r > 0) t += (dx * vy[i] - dy * vx[i]) / r;
  }
  return t / static_cast<double>(x.size());
}
}  // namespace

Observables observe(const State& s) {
  Observables o;
  double cx, cy;
  node_centroid(s, cx, cy);
  const int nb = s.n_boids();
  double sx = 0, sy = 0, speed = 0;
  for (int i = 0; i < nb; ++i) {
    sx += s.vx[i], sy += s.vy[i];
    speed += std::hypot(s.vx[i], s.vy[i]);
  }
  if (nb > 0) {
    o.mean_speed = speed / nb;
    o.polarization = std::hypot(sx, sy) / nb;
  }
  o.boid_tangential = mean_tangential(s.x, s.y, s.vx, s.vy, cx, cy);
  o.node_tangential = mean_tangential(s.nx, s.ny, s.ux, s.uy, cx, cy);
  const int nn = s.n_nodes();
  double twice_area = 0;
  for (int i = 0; i < nn; ++i) {
    const int j = (i + 1) % nn;
    o.perimeter += std::hypot(s.nx[j] - s.nx[i], s.ny[j] - s.ny[i]);
    twice_area += s.nx[i] * s.ny[j] - s.nx[j] * s.ny[i];
  }
  o.area = 0.5 * std::fabs(twice_area);
  o.escaped = count_escaped(s);
  return o;
}

}  // namespace boidloop
