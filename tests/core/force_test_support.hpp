#pragma once
// Finite-difference gradients of the energies, for the force tests.

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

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

/// Expects (fx, fy), the force on element i of the coordinates (cx, cy), to be -grad energy
/// within a relative 1e-6 (central differences of step 1e-7); false, checking nothing, where the
/// force is below 1e-9.
inline bool expect_minus_gradient(const std::function<double(const State&)>& energy, const State& s,
                                  std::vector<double> State::*cx, std::vector<double> State::*cy,
                                  int i, double fx, double fy, const char* what) {
  if (std::hypot(fx, fy) < 1e-9) return false;
  const double gx = minus_gradient(energy, s, cx, i, 1e-7);
  const double gy = minus_gradient(energy, s, cy, i, 1e-7);
  EXPECT_LE(vector_rel(gx, gy, fx, fy), 1e-6) << what << " " << i;
  return true;
}

}  // namespace boidloop::testing
