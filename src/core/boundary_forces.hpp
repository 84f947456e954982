#pragma once
// Forces within the boundary loop: bending, Eq. (15); springs, Eq. (18); damping, Eq. (19).

#include "core/force_buffers.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

/// Bend + spring + damp on every node; adds into f.nx, f.ny.
void add_boundary_forces(const Model& m, const State& s, Forces& f, int threads);

}  // namespace boidloop
