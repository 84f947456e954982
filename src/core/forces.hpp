#pragma once
// Force buffers and the pair laws of Sec. II. Every force function is pure: it reads the State
// (through the NeighbourGrid's copies) and adds into a Forces buffer; only the integrator writes
// the State. Each particle sums its own neighbours in a fixed order, so the result does not depend
// on the number of threads.

#include <cmath>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/model.hpp"
#include "core/pair_list.hpp"
#include "core/portable_math.hpp"
#include "core/simd.hpp"
#include "core/state.hpp"

namespace boidloop {

struct Forces {
  std::vector<double> bx, by;                             // on boids
  std::vector<double> nx, ny;                             // on nodes
  void reset(int n_boids, int n_nodes, int threads = 1);  // resize and zero
};

/// What each boid (in cell order) gathers from its pairs: the repel force (fx, fy) and the
/// velocity sum w of Eq. (7) (wx, wy), as one vector, so that a pair updates its partner with one
/// load, one add and one store.
struct BoidSums {
  v4d fw;  // fx, fy, wx, wy
};

/// Scratch of the pair forces, kept between steps to avoid allocation.
struct ForceScratch {
  // Per block of rows (row_blocks): its own pairs, and those joining it to the rows below (each
  // list keeps its size from step to step: one list for both would regrow, and zero, every step).
  std::vector<PairList> boid_pairs, pairs_from_below;
  PairList node_pairs;
  std::vector<BoidSums> sums;
  std::vector<unsigned char> aligns;  // 1 where a boid has a neighbour within d_align (Eq. 7)
};

/// The repel law of Eq. (4) between boids at separation 0 < r < 2 d_repel, as force / r:
/// (m_boid U_repel / d_repel) e^{-r/d_repel} / r, so that F_i = over_r(r) (x_i - x_j).
/// (The exponent is -r times 1/d_repel: a multiply is cheaper than a second division.)
struct RepelLaw {
  double c, inv_d, cut2;
  explicit RepelLaw(const Model& m)
      : c(m.m_boid * m.u_repel / m.d_repel),
        inv_d(1.0 / m.d_repel),
        cut2(m.cut_repel() * m.cut_repel()) {}
  double over_r(double r) const { return c * pmath::exp_negative(-r * inv_d) / r; }
};

/// The same law in single precision (pair_precision = mixed), for F = float or v8f, lane by lane
/// the same bits. The exponent is held above -80, inside exp_negative_single's range, which
/// changes nothing within the cutoff (there it is above -2); lanes beyond it are discarded.
struct RepelLawSingle {
  float c, inv_d;
  explicit RepelLawSingle(const Model& m)
      : c(static_cast<float>(m.m_boid * m.u_repel / m.d_repel)),
        inv_d(static_cast<float>(1.0 / m.d_repel)) {}
  template <class F>
  F over_r(F r) const {
    return c * pmath::exp_negative_single(at_least(-r * inv_d, -80.0f)) / r;
  }
  /// r^2 from the double r^2 of the pair list: rounded once, and held above 1e-30 so that two
  /// boids too close for single precision still meet a finite force (as in double).
  static float r2_of(double r2) { return at_least(static_cast<float>(r2), 1e-30f); }
};

/// The node-boid law of Eq. (20) at 0 < r < 3 d_interact, as force / r: F_interact e^{-r/d} / r.
struct InteractLaw {
  double f, inv_d, cut2;
  explicit InteractLaw(const Model& m)
      : f(m.f_interact), inv_d(1.0 / m.d_interact), cut2(m.cut_interact() * m.cut_interact()) {}
  double over_r(double r) const { return f * pmath::exp_negative(-r * inv_d) / r; }
};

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
