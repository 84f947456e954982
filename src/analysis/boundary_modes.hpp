#pragma once
// Fourier modes of the loop's shape (docs/model.md, "Boundary shape measures"; Sec. III C). Node i
// has radius r_i and angle theta_i about the node centroid, and
//   A_0 = <r>,  A_m = 2 |<r_i e^{i m theta_i}>|  (m >= 1, averages over nodes),
// with phase phi_m = -arg <r_i e^{i m theta_i}>, so that R(theta) = sum_m A_m cos(m theta + phi_m).
//
// The plain node average is docs/model.md's definition. It is the Fourier series of R(theta) only
// when the nodes sit at equal angles; nodes at equal arc length (a loop with stiff springs) are
// denser where r is large, and for r = R(1 + eps cos m theta) the node average gives A_m ~ 2 eps R.
// The angle-weighted average (each node weighted by half the angle between its neighbours) gives
// the Fourier amplitudes of R(theta) itself, eps R, for any node spacing of a star-shaped loop.

#include <vector>

#include "core/state.hpp"

namespace boidloop {

struct BoundaryModes {
  double cx = 0, cy = 0;          // the node centroid the modes are taken about
  std::vector<double> amplitude;  // A_m / R for m = 0..m_max
  std::vector<double> phase;      // phi_m in [-pi, pi]; phase[0] = 0
  int m_max() const { return static_cast<int>(amplitude.size()) - 1; }
};

enum class ModeAverage { nodes, angle };

/// Each node's weight in the angle average: half the angle from node i-1 to node i+1 (theta_i
/// the node angles in loop order), normalised to sum to 1 (uniform if they cannot be).
std::vector<double> angle_weights(const std::vector<double>& theta);

/// The modes m = 0..m_max of the node polygon of `s` (all zero when it has no nodes).
BoundaryModes boundary_modes(const State& s, int m_max = 40, ModeAverage avg = ModeAverage::nodes);

/// sum_{m = m_lo..m_hi} A_m / R, the band sums of Fig. 4: (3, 7) for Fig. 4(a), (10, 20) for
/// Fig. 4(b). Modes above m_max are left out.
double band_sum(const BoundaryModes& modes, int m_lo, int m_hi);

struct DominantMode {
  int m = 0;             // the m >= m_min with the largest A_m (0 when there is none)
  double amplitude = 0;  // its A_m / R
  double relative = 0;   // its A_m / A_0
};

DominantMode dominant_mode(const BoundaryModes& modes, int m_min = 2);

}  // namespace boidloop
