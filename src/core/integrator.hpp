#pragma once
// The only code that changes a position or a velocity. (The grid phase of Simulation::step
// reorders the boids into cell order, which moves values without changing any.)

#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

/// Advances `s` by one step dt under the forces `f` (computed from `s`).
/// Semi-implicit Euler (default, docs/model.md): v <- v + dt F/m, then x <- x + dt v with the new
/// v; the scheme of both of the authors' codes, stable for omega dt < 2. Explicit Euler (Eqs. 1-2,
/// 8-9 as printed): x <- x + dt v with the old v; unstable at Table I.
/// With noise_rot or reverse_rate (docs/model.md, Extensions), each boid's velocity is then turned
/// and perhaps reversed, after v <- v + dt F/m and before x <- x + dt v (semi-implicit; explicit
/// Euler: after both, so the new v moves the boid from the next step on), by draws keyed by
/// (seed, s.step, the boid's id): `ids` gives the id of each boid of `s` (null: its index), so
/// that where a boid is stored changes no draw. `scratch` keeps the turns' buffers between steps
/// (null: buffers of this call).
void integrate(const Model& m, const Forces& f, State& s, int threads, const int* ids = nullptr,
               NoiseScratch* scratch = nullptr);

}  // namespace boidloop
