#pragma once
// Which boids are inside the loop: the even-odd (crossing number) rule against the polygon of the
// nodes in loop order.

#include "core/state.hpp"

namespace boidloop {

/// True when (x, y) lies inside the closed polygon (px[i], py[i]).
bool inside_polygon(double x, double y, const double* px, const double* py, int n);

/// The number of boids outside the loop.
int count_escaped(const State& s);

}  // namespace boidloop
