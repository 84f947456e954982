#pragma once
// Observables of one State, all about the node centroid (the frame the paper's pictures use).

#include "core/state.hpp"

namespace boidloop {

struct Observables {
  double mean_speed = 0;    // <|v|> / v0
  double polarization = 0;  // |sum v| / (N v0)
  double boid_tangential =
      0;  // <v . theta_hat> / v0 about the node centroid (> 0: counter-clockwise)
  double node_tangential = 0;  // <u . theta_hat> / v0 about the node centroid
  double perimeter = 0;        // loop length / R
  double area = 0;             // enclosed area / R^2 (shoelace)
  int escaped = 0;             // boids outside the loop (point in polygon)
};

/// The node centroid (x, y).
void node_centroid(const State& s, double& cx, double& cy);

Observables observe(const State& s);

}  // namespace boidloop
