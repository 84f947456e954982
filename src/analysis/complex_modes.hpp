#pragma once
// Complex Fourier modes of fields along the loop (Sec. III C, tested mode by mode). Node i has
// angle theta_i about the node centroid and weight w_i, half the angle between its neighbours
// (boundary_modes.hpp, the angle average), and a field f_i has the modes
//   f_m = 2 sum_i w_i f_i e^{-i m theta_i}   (m >= 1),   f_0 = sum_i w_i f_i,
// so that f(theta) = Re sum_m f_m e^{i m theta}. For the radius, c_m = A_m e^{i phi_m} of
// boundary_modes() with ModeAverage::angle; a wave A cos(m theta - omega t) travelling
// counter-clockwise has c_m = A e^{-i omega t}: a positive omega of c_m ~ e^{-i omega t} is a wave
// that travels counter-clockwise.

#include <complex>
#include <span>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"

namespace boidloop {

using ModeVector = std::vector<std::complex<double>>;  // index m = 0..m_max

/// The node angles about the node centroid (cx, cy), in loop order.
std::vector<double> node_angles(const State& s, double cx, double cy);

/// The modes m = 0..m_max of the field `f` (one value per node) at the node angles `theta`.
ModeVector field_modes(std::span<const double> theta, std::span<const double> f, int m_max);

/// The modes c_m of the node radius about the node centroid (the radial displacement from the
/// circle for m >= 1; c_0 = <r>). All zero without nodes.
ModeVector displacement_modes(const State& s, int m_max = 40);

/// The modes p_m of the swim pressure along the loop: the outward normal component of the
/// node-boid force of Eq. (20) per unit length (swim_pressure's profile). All pairs:
/// O(N_boids N_nodes).
ModeVector pressure_modes(const Model& model, const State& s, int m_max = 40);

/// The loop's mean angular velocity about the node centroid, <(r x u) / r^2> over the nodes
/// (> 0: counter-clockwise); 0 without nodes. Waves are measured relative to it.
double loop_rotation(const State& s);

}  // namespace boidloop
