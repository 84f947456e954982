#pragma once
// Finite-difference gradients of the energies, for the force tests.

#include <cmath>
#include <functional>

#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop::testing {

/// -dE/dq by central differences, where q is element i of the member array `coord` of the state.
inline double minus_gradient(const std::function<double(const State&)>& energy, State s,
                             std::vector<double> State::*coord, int i, double h = 1e-6) {
  const double q = (s.*coord)[i];
  (s.*coord)[i] = q + h;
  const double ep = energy(s);
  (s.*coord)[i] = q - h;
  const double em = energy(s);
  return -(ep - em) / (2 * h);
}

/// |a - b| / |b| for 2-vectors, with |b| floored at `floor`.
inline double vector_rel(double ax, double ay, double bx, double by, double floor = 1e-12) {
  return std::hypot(ax - bx, ay - by) / std::max(std::hypot(bx, by), floor);
}

}  // namespace boidloop::testing
