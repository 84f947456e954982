#pragma once
// |(x, y)| without std::hypot's overflow guard, which costs several times more and is not needed
// for positions and velocities of order one.

#include <cmath>

namespace boidloop {

inline double norm(double x, double y) {
  return std::sqrt(x * x + y * y);
}

}  // namespace boidloop
