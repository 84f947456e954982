#pragma once
// Per-step checks: a value that turns non-finite stops the run with the particle, the quantity
// and the step.

#include <optional>
#include <stdexcept>
#include <string>

#include "core/state.hpp"

namespace boidloop {

/// Thrown by Simulation::step when check_finite finds a problem; what() is the message.
class NonFiniteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "boid 17: vx = nan at step 1234 (t = 6.17)" for the first non-finite value, or nothing.
std::optional<std::string> check_finite(const State& s, double dt);

}  // namespace boidloop
