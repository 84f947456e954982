#include "core/integrator.hpp"
#include "core/parallel.hpp"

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

}  // namespace

void integrate(const Model& m, const Forces& f, State& s, int threads) {
  advance(m.integrator, m.dt, m.dt / m.m_boid, f.bx, f.by, s.x, s.y, s.vx, s.vy, threads);
  advance(m.integrator, m.dt, m.dt / m.m_node, f.nx, f.ny, s.nx, s.ny, s.ux, s.uy, threads);
  ++s.step;
}

}  // namespace boidloop
