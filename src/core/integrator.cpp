#include "core/integrator.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "core/portable_math.hpp"
#include "core/rng.hpp"

namespace boidloop {

namespace {

void advance(Integrator scheme, double dt, double dt_over_m, const std::vector<double>& fx,
             const std::vector<double>& fy, std::vector<double>& x, std::vector<double>& y,
             std::vector<double>& vx, std::vector<double>& vy, int threads) {
  const int n = static_cast<int>(x.size());
  if (scheme == Integrator::semi_implicit) {
    parallel_for(threads, n, [&](int i) {
      vx[i] += dt_over_m * fx[i];
      vy[i] += dt_over_m * fy[i];
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
    });
  } else {
    parallel_for(threads, n, [&](int i) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      vx[i] += dt_over_m * fx[i];
      vy[i] += dt_over_m * fy[i];
    });
  }
}

// The rotation and the reversal of one boid's velocity in step `step` (docs/model.md,
// Extensions), from the draws of its initial index `id`.
struct VelocityNoise {
  std::uint64_t seed, step;
  double angle_scale;  // sqrt(2 D_r dt); 0: no rotation
  double p_reverse;    // 1 - e^{-rate dt}; 0: no reversal
  void apply(std::uint64_t id, double& vx, double& vy) const {
    if (angle_scale > 0) {
      const double a = angle_scale * rng::normal(seed, rng::kRotationStreams + step, id);
      double s, c;
      pmath::sincos(a, s, c);
      const double rx = c * vx - s * vy, ry = s * vx + c * vy;
      vx = rx, vy = ry;
    }
    if (p_reverse > 0 && rng::uniform(seed, rng::kReversalStreams + step, id) < p_reverse)
      vx = -vx, vy = -vy;
  }
};

// The boids' step with the noise: the same operations as advance() for the forces and positions,
// the noise between the velocity and the position updates (semi-implicit) or after both
// (explicit Euler, where the turned velocity moves the boid in the next step).
void advance_with_noise(const Model& m, const VelocityNoise& noise, const Forces& f, State& s,
                        const int* ids, int threads) {
  const int n = s.n_boids();
  const double dt = m.dt, dt_over_m = m.dt / m.m_boid;
  const bool semi = m.integrator == Integrator::semi_implicit;
  parallel_for(threads, n, [&](int i) {
    const auto id = static_cast<std::uint64_t>(ids != nullptr ? ids[i] : i);
    double vx = s.vx[i], vy = s.vy[i];
    if (!semi) s.x[i] += dt * vx, s.y[i] += dt * vy;
    vx += dt_over_m * f.bx[i];
    vy += dt_over_m * f.by[i];
    noise.apply(id, vx, vy);
    if (semi) s.x[i] += dt * vx, s.y[i] += dt * vy;
    s.vx[i] = vx, s.vy[i] = vy;
  });
}

// The nodes of a loop that varies (Model::profiled): each with dt / m_i.
void advance_nodes(const Model& m, const Forces& f, State& s, int threads) {
  const bool semi = m.integrator == Integrator::semi_implicit;
  const double dt = m.dt;
  parallel_for(threads, s.n_nodes(), [&](int i) {
    const double dt_over_m = dt / m.m_nodes[i];
    if (!semi) s.nx[i] += dt * s.ux[i], s.ny[i] += dt * s.uy[i];
    s.ux[i] += dt_over_m * f.nx[i];
    s.uy[i] += dt_over_m * f.ny[i];
    if (semi) s.nx[i] += dt * s.ux[i], s.ny[i] += dt * s.uy[i];
  });
}

}  // namespace

void integrate(const Model& m, const Forces& f, State& s, int threads, const int* ids) {
  if (m.velocity_noise()) {
    const VelocityNoise noise{m.seed, static_cast<std::uint64_t>(s.step),
                              m.noise_rot > 0 ? std::sqrt(2.0 * m.noise_rot * m.dt) : 0.0,
                              m.reverse_rate > 0 ? 1.0 - pmath::exp(-m.reverse_rate * m.dt) : 0.0};
    advance_with_noise(m, noise, f, s, ids, threads);
  } else {
    advance(m.integrator, m.dt, m.dt / m.m_boid, f.bx, f.by, s.x, s.y, s.vx, s.vy, threads);
  }
  if (m.profiled())
    advance_nodes(m, f, s, threads);
  else
    advance(m.integrator, m.dt, m.dt / m.m_node, f.nx, f.ny, s.nx, s.ny, s.ux, s.uy, threads);
  ++s.step;
}

}  // namespace boidloop
