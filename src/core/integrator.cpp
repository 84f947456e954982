#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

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

// The rotation and the reversal of one boid's velocity in one step (docs/model.md,
// Extensions), from the draws of its initial index `id`.
struct VelocityNoise {
  const double* cos_turn = nullptr;  // by id (draw_turns); null: no rotation
  const double* sin_turn = nullptr;
  std::uint64_t reversal_key = 0;  // of stream kReversalStreams + step
  double p_reverse = 0;            // 1 - e^{-rate dt}; 0: no reversal
  void apply(std::uint64_t id, double& vx, double& vy) const {
    if (cos_turn != nullptr) {
      const double c = cos_turn[id], s = sin_turn[id];
      const double rx = c * vx - s * vy, ry = s * vx + c * vy;
      vx = rx, vy = ry;
    }
    if (p_reverse > 0 && rng::uniform_of(rng::keyed_bits(reversal_key, id)) < p_reverse)
      vx = -vx, vy = -vy;
  }
};

// cos and sin of the turn sqrt(2 D_r dt) xi of the boids of initial index 0 .. n - 1 in step
// `step`, xi normal number id of stream kRotationStreams + step: one pass in the order of the
// ids, four at a time without branches (the boids' pass then reads them through their ids).
// Pieces of an even number of ids, so that no Box-Muller pair is split, run on threads above
// kParallelMinItems.
void draw_turns(const Model& m, std::uint64_t step, int n, NoiseScratch& turns, int threads) {
  turns.cos_turn.resize(static_cast<std::size_t>(n));
  turns.sin_turn.resize(static_cast<std::size_t>(n));
  const double scale = std::sqrt(2.0 * m.noise_rot * m.dt);
  constexpr int kPiece = 4096;
  parallel_pieces(threads, (n + kPiece - 1) / kPiece, n, [&](int piece) {
    const int begin = piece * kPiece, len = std::min(kPiece, n - begin);
    double* sin_turn = turns.sin_turn.data() + begin;  // first the normals, then their sines
    double* cos_turn = turns.cos_turn.data() + begin;
    rng::normals(m.seed, rng::kRotationStreams + step, static_cast<std::uint64_t>(begin), len,
                 sin_turn);
    int j = 0;
    for (; j + 4 <= len; j += 4) {
      v4d a, s, c;
      std::memcpy(&a, sin_turn + j, sizeof a);
      pmath::sincos_lanes(a * scale, s, c);
      std::memcpy(sin_turn + j, &s, sizeof s);
      std::memcpy(cos_turn + j, &c, sizeof c);
    }
    for (; j < len; ++j) pmath::sincos_lanes(sin_turn[j] * scale, sin_turn[j], cos_turn[j]);
  });
}

VelocityNoise velocity_noise(const Model& m, std::uint64_t step, int n, NoiseScratch& turns,
                             int threads) {
  VelocityNoise noise;
  if (m.noise_rot > 0) {
    draw_turns(m, step, n, turns, threads);
    noise.cos_turn = turns.cos_turn.data(), noise.sin_turn = turns.sin_turn.data();
  }
  if (m.reverse_rate > 0) {
    noise.reversal_key = rng::stream_key(m.seed, rng::kReversalStreams + step);
    noise.p_reverse = 1.0 - pmath::exp(-m.reverse_rate * m.dt);
  }
  return noise;
}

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

void integrate(const Model& m, const Forces& f, State& s, int threads, const int* ids,
               NoiseScratch* scratch) {
  if (m.velocity_noise()) {
    NoiseScratch local;
    NoiseScratch& turns = scratch != nullptr ? *scratch : local;
    const VelocityNoise noise =
        velocity_noise(m, static_cast<std::uint64_t>(s.step), s.n_boids(), turns, threads);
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
