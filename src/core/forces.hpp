#pragma once
// Force buffers and the pair laws of Sec. II. Every force function is pure: it reads the State
// (through the NeighbourGrid's copies) and adds into a Forces buffer; only the integrator writes
// the State. Each particle sums its own neighbours in a fixed order, so the result does not depend
// on the number of threads.

#include <cmath>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/model.hpp"
#include "core/portable_math.hpp"
#include "core/state.hpp"

namespace boidloop {

struct Forces {
  std::vector<double> bx, by;  // on boids
  std::vector<double> nx, ny;  // on nodes
  void reset(int n_boids, int n_nodes);  // resize and zero
};

/// Magnitude / r of the repel force of Eq. (4) at separation r (0 < r < 2 d_repel):
/// (m_boid U_repel / d_repel) e^{-r/d_repel} / r, so that F = this * (x_i - x_j).
inline double repel_over_r(const Model& m, double r) {
  return m.m_boid * m.u_repel / m.d_repel * pmath::exp(-r / m.d_repel) / r;
}

/// Magnitude / r of the node-boid force of Eq. (20) (0 < r < 3 d_interact).
inline double interact_over_r(const Model& m, double r) {
  return m.f_interact * pmath::exp(-r / m.d_interact) / r;
}

/// The align force of Eqs. (5)-(6) on a boid of velocity v whose neighbours' velocities sum to w
/// (Eq. 7); `has_neighbours` false means w = v_i. |w| = 0 gives w_hat = 0.
inline void align_force(const Model& m, double vx, double vy, double wx, double wy,
                        bool has_neighbours, double& fx, double& fy) {
  if (!has_neighbours) wx = vx, wy = vy;
  const double w = std::sqrt(wx * wx + wy * wy);
  const double hx = w > 0 ? wx / w : 0.0, hy = w > 0 ? wy / w : 0.0;
  const double c = m.alpha_align * m.m_boid;
  fx = c * (hx - vx);  // v0 = 1
  fy = c * (hy - vy);
}

}  // namespace boidloop
