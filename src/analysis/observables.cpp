#include "analysis/observables.hpp"
#include "analysis/norm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/loop_band.hpp"
#include "analysis/loop_crossing.hpp"
#include "core/containment.hpp"
#include "core/force_buffers.hpp"
#include "core/interact_forces.hpp"

namespace boidloop {

namespace {
// Mean of v . theta_hat about (cx, cy); a particle exactly at the centre has no direction.
double mean_tangential(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& vx, const std::vector<double>& vy, double cx,
                       double cy) {
  if (x.empty()) return 0;
  double t = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - cx, dy = y[i] - cy;
    const double r = norm(dx, dy);
    if (r > 0) t += (dx * vy[i] - dy * vx[i]) / r;
  }
  return t / static_cast<double>(x.size());
}

// Squared distance from (x, y) to the segment from (ax, ay) to (bx, by).
double segment_distance2(double x, double y, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay;
  const double e2 = ex * ex + ey * ey;
  double t = e2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / e2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = x - (ax + t * ex), dy = y - (ay + t * ey);
  return dx * dx + dy * dy;
}

// Mean speed, polarization, mean tangential velocity, angular momentum and dispersion, with
// each boid's |r| and |v| found once.
void add_boid_measures(const State& s, double cx, double cy, Observables& o) {
  const int nb = s.n_boids();
  if (nb == 0) return;
  double mx = 0, my = 0, speed = 0, tangential = 0, l = 0, l_norm = 0;
  for (int i = 0; i < nb; ++i) {
    mx += s.vx[i], my += s.vy[i];
    const double dx = s.x[i] - cx, dy = s.y[i] - cy;
    const double r = norm(dx, dy), v = norm(s.vx[i], s.vy[i]);
    const double r_cross_v = dx * s.vy[i] - dy * s.vx[i];
    speed += v;
    if (r > 0) tangential += r_cross_v / r;
    l += r_cross_v;
    l_norm += r * v;
  }
  o.mean_speed = speed / nb;
  o.polarization = norm(mx, my) / nb;
  o.boid_tangential = tangential / nb;
  o.angular_momentum = l_norm > 0 ? l / l_norm : 0.0;
  mx /= nb, my /= nb;
  double var = 0;
  for (int i = 0; i < nb; ++i) {
    const double dx = s.vx[i] - mx, dy = s.vy[i] - my;
    var += dx * dx + dy * dy;
  }
  o.dispersion = std::sqrt(var / nb);
}

double border_fraction(const State& s, double band) {
  const int nb = s.n_boids();
  if (nb == 0) return 0;
  const LoopBand loop(s, band);
  int near = 0;
  for (int i = 0; i < nb; ++i) near += loop.near(s.x[i], s.y[i]);
  return static_cast<double>(near) / nb;
}

double max_spring_strain(const State& s) {
  const int nn = s.n_nodes();
  if (nn == 0) return 0;
  const double ds = 2 * std::numbers::pi / nn;
  double worst = 0;
  for (int i = 0; i < nn; ++i) {
    const int j = (i + 1) % nn;
    const double r = norm(s.nx[j] - s.nx[i], s.ny[j] - s.ny[i]);
    worst = std::max(worst, std::fabs(r - ds) / ds);
  }
  return worst;
}

// The centroid's velocity U (the mean node velocity) and the nodes' mean angular velocity about
// the centroid, (r x (u - U)) / |r|^2 (a node at the centroid has none).
void add_node_motion(const State& s, double cx, double cy, Observables& o) {
  const int nn = s.n_nodes();
  if (nn == 0) return;
  double ux = 0, uy = 0;
  for (int i = 0; i < nn; ++i) ux += s.ux[i], uy += s.uy[i];
  ux /= nn, uy /= nn;
  double spin = 0;
  for (int i = 0; i < nn; ++i) {
    const double dx = s.nx[i] - cx, dy = s.ny[i] - cy, r2 = dx * dx + dy * dy;
    if (r2 > 0) spin += (dx * (s.uy[i] - uy) - dy * (s.ux[i] - ux)) / r2;
  }
  o.centroid_vx = ux, o.centroid_vy = uy;
  o.node_spin = spin / nn;
}

// Twice the signed area of the node polygon: > 0 when the loop runs counter-clockwise.
double twice_signed_area(const State& s) {
  const int nn = s.n_nodes();
  double a = 0;
  for (int i = 0; i < nn; ++i) {
    const int j = (i + 1) % nn;
    a += s.nx[i] * s.ny[j] - s.nx[j] * s.ny[i];
  }
  return a;
}
}  // namespace

double distance_to_loop(const State& s, double x, double y) {
  const int nn = s.n_nodes();
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < nn; ++k) {
    const int j = (k + 1) % nn;
    best = std::min(best, segment_distance2(x, y, s.nx[k], s.ny[k], s.nx[j], s.ny[j]));
  }
  return std::sqrt(best);
}

Observables observe(const State& s) {
  return observe(s, ObserveOptions{});
}

Observables observe(const State& s, const ObserveOptions& opt) {
  Observables o;
  double cx, cy;
  node_centroid(s, cx, cy);
  add_boid_measures(s, cx, cy, o);
  o.node_tangential = mean_tangential(s.nx, s.ny, s.ux, s.uy, cx, cy);
  const int nn = s.n_nodes();
  for (int i = 0; i < nn; ++i) {
    const int j = (i + 1) % nn;
    o.perimeter += norm(s.nx[j] - s.nx[i], s.ny[j] - s.ny[i]);
  }
  o.area = 0.5 * std::fabs(twice_signed_area(s));
  o.escaped = count_escaped(s);

  o.rotation = (o.boid_tangential > 0) - (o.boid_tangential < 0);
  o.area_ratio = o.area / std::numbers::pi;
  o.perimeter_ratio = o.perimeter / (2 * std::numbers::pi);
  o.border_fraction = border_fraction(s, opt.band);
  o.max_spring_strain = max_spring_strain(s);
  add_node_motion(s, cx, cy, o);
  o.loop_crossed = loop_crosses_itself(s) ? 1 : 0;
  return o;
}

SwimPressure swim_pressure(const Model& m, const State& s) {
  SwimPressure p;
  const int nn = s.n_nodes();
  if (nn < 3) return p;
  Forces f;
  f.reset(s.n_boids(), nn);
  add_interact_forces_all_pairs(m, s, f);
  // Counter-clockwise loops have the outside on the right of the direction of travel.
  const double turn = twice_signed_area(s) >= 0 ? 1.0 : -1.0;
  p.profile.assign(static_cast<std::size_t>(nn), 0.0);
  double perimeter = 0;
  for (int i = 0; i < nn; ++i) {
    const int prev = (i + nn - 1) % nn, next = (i + 1) % nn;
    const double tx = s.nx[next] - s.nx[prev], ty = s.ny[next] - s.ny[prev];
    const double t = norm(tx, ty);
    const double normal_force = t > 0 ? turn * (f.nx[i] * ty - f.ny[i] * tx) / t : 0.0;
    const double length = 0.5 * (norm(s.nx[i] - s.nx[prev], s.ny[i] - s.ny[prev]) +
                                 norm(s.nx[next] - s.nx[i], s.ny[next] - s.ny[i]));
    p.profile[i] = length > 0 ? normal_force / length : 0.0;
    p.outward_force += normal_force;
    perimeter += length;
  }
  p.pressure = perimeter > 0 ? p.outward_force / perimeter : 0.0;
  return p;
}

}  // namespace boidloop
