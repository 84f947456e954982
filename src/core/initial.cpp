#include "core/initial.hpp"

#include <cmath>
#include <numbers>

#include "core/portable_math.hpp"
#include "core/rng.hpp"

namespace boidloop {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRotation = 0.8;  // v0, Appendix A1
constexpr double kJitter = 0.1;    // v0, Appendix A1
}  // namespace

State initial_state(const Params& p) {
  State s;
  s.resize(p.n_boids, p.n_nodes);
  const double r_in2 = p.inner_radius * p.inner_radius;
  const double r_out2 = p.init_radius * p.init_radius;
  for (int i = 0; i < p.n_boids; ++i) {
    const auto stream = static_cast<std::uint64_t>(i);
    // Uniform in area: r^2 uniform in [r_in^2, r_out^2).
    const double r = std::sqrt(r_in2 + (r_out2 - r_in2) * rng::uniform(p.seed, stream, 0));
    double sin_t, cos_t, sin_j, cos_j;
    pmath::sincos(kTwoPi * rng::uniform(p.seed, stream, 1), sin_t, cos_t);
    pmath::sincos(kTwoPi * rng::uniform(p.seed, stream, 2), sin_j, cos_j);
    s.x[i] = r * cos_t;
    s.y[i] = r * sin_t;
    s.vx[i] = kJitter * cos_j;
    s.vy[i] = kJitter * sin_j;
    if (p.start == Start::rotating) {
      s.vx[i] += -kRotation * sin_t;
      s.vy[i] += kRotation * cos_t;
    }
  }
  for (int k = 0; k < p.n_nodes; ++k) {
    double sn, cs;
    pmath::sincos(kTwoPi * k / p.n_nodes, sn, cs);
    s.nx[k] = cs;
    s.ny[k] = sn;
  }
  return s;
}

}  // namespace boidloop
