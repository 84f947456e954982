#pragma once
// Observables of one State, all about the node centroid (the frame the paper's pictures use).
// Units R = v0 = M_boids = 1, so "/ v0" and "/ R" are implicit in the numbers.

#include <vector>

#include "core/model.hpp"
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

  int rotation = 0;              // sign of boid_tangential: +1 counter-clockwise, -1, or 0
  double angular_momentum = 0;   // sum (r x v) / sum |r| |v| about the node centroid, in [-1, 1]
  double dispersion = 0;         // sqrt(<|v - <v>|^2>) / v0
  double area_ratio = 0;         // area / (pi R^2)
  double perimeter_ratio = 0;    // perimeter / (2 pi R)
  double border_fraction = 0;    // fraction of boids closer than ObserveOptions::band to the loop
  double max_spring_strain = 0;  // max_i |r_{i,i+1} - delta_s| / delta_s, delta_s = 2 pi R / N
  // The loop as a swimmer (docs/model.md, Extensions).
  double centroid_vx = 0, centroid_vy = 0;  // the node centroid's velocity: mean node velocity
  double node_spin = 0;  // t_R^-1: mean over nodes of (r x (u - U)) / |r|^2 about the centroid
  int loop_crossed = 0;  // 1 when the loop crosses or touches itself (analysis/loop_crossing)
};

struct ObserveOptions {
  double band = 0.1;  // width / R of the band along the loop that border_fraction counts
};

/// The distance from (x, y) to the closed polygon of the nodes in loop order (inside or outside),
/// over all segments: O(N_nodes).
double distance_to_loop(const State& s, double x, double y);

/// Everything above; border_fraction with the default band. The escape count is O(N_boids
/// N_nodes), the rest O(N_boids + N_nodes).
Observables observe(const State& s);
Observables observe(const State& s, const ObserveOptions& opt);

/// Swim pressure on the loop from the node-boid forces of Eq. (20).
struct SwimPressure {
  double outward_force = 0;     // sum_i F_i . n_i: total outward node-boid force on the nodes
  double pressure = 0;          // outward_force / perimeter: force per unit length
  std::vector<double> profile;  // per node F_i . n_i / l_i, l_i = half the two adjacent segments
};

/// The swim pressure of `s`. n_i is the outward unit normal at node i, perpendicular to the chord
/// from node i-1 to node i+1 (the loop may run either way round). All pairs: O(N_boids N_nodes).
SwimPressure swim_pressure(const Model& m, const State& s);

}  // namespace boidloop
