#pragma once
// Initial conditions of Appendix A1.

#include "core/params.hpp"
#include "core/state.hpp"

namespace boidloop {

/// Boids uniform in the annulus inner_radius < r < init_radius (default: the disc r < 0.9 R); a
/// rotating start gives each 0.8 v0 counter-clockwise about the centre plus 0.1 v0 at a uniform
/// random angle, a still start the random part alone. Nodes equally spaced on the circle r = R, at
/// rest. Boid i uses draws 0, 1, 2 of stream i under params.seed, whatever the thread count.
State initial_state(const Params& params);

}  // namespace boidloop
