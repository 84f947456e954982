#pragma once
// The force laws of Sec. II, one pair or one node at a time: boid repel, Eq. (4); boid align,
// Eqs. (5)-(7); loop bending, Eq. (15); springs, Eq. (18); damping, Eq. (19); node-boid repel,
// Eq. (20). Each is built once per step from the Model and holds its constants; the kernels that
// loop over pairs and nodes (boid_forces, boundary_forces, interact_forces) call them.

#include <cmath>

#include "core/model.hpp"
#include "core/portable_math.hpp"
#include "core/simd.hpp"

namespace boidloop {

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

/// The same law, Eq. (4), in single precision (pair_precision = mixed), for F = float or v8f,
/// lane by lane the same bits. The exponent is held above -80, inside exp_negative_single's range,
/// which changes nothing within the cutoff (there it is above -2); lanes beyond it are discarded.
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

/// The bending force of Eq. (15) on node i, one coordinate at a time from those of nodes i - 2 to
/// i + 2: -(alpha_bend / Delta s^3) (y_{i-2} - 4 y_{i-1} + 6 y_i - 4 y_{i+1} + y_{i+2}), with the
/// fixed rest Delta s (docs/model.md), not the current segment length.
struct BendLaw {
  double c;
  explicit BendLaw(const Model& m) : c(-m.alpha_bend / (m.delta_s * m.delta_s * m.delta_s)) {}
  double force(double ym2, double ym1, double y, double yp1, double yp2) const {
    return c * (ym2 - 4.0 * ym1 + 6.0 * y - 4.0 * yp1 + yp2);
  }
};

/// The spring of Eq. (18) to neighbour j, with (dx, dy) = y_i - y_j at distance r:
/// -k_s (r - Delta s) (y_i - y_j) / r, added into (fx, fy). Coincident nodes have no direction and
/// exert nothing.
struct SpringLaw {
  double k_s, rest;
  explicit SpringLaw(const Model& m) : k_s(m.k_s), rest(m.delta_s) {}
  SpringLaw(double k, double rest_length) : k_s(k), rest(rest_length) {}
  void add(double dx, double dy, double& fx, double& fy) const {
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r == 0) return;
    const double k = -k_s * (r - rest) / r;
    fx += k * dx;
    fy += k * dy;
  }
};

/// The damping of Eq. (19) on a node of velocity u, one coordinate at a time: -m_node gamma u.
struct DampLaw {
  double c;
  explicit DampLaw(const Model& m) : c(-m.m_node * m.gamma_damp) {}
  double force(double u) const { return c * u; }
};

/// The node-boid law of Eq. (20) at 0 < r < 3 d_interact, as force / r: F_interact e^{-r/d} / r.
struct InteractLaw {
  double f, inv_d, cut2;
  explicit InteractLaw(const Model& m)
      : f(m.f_interact), inv_d(1.0 / m.d_interact), cut2(m.cut_interact() * m.cut_interact()) {}
  double over_r(double r) const { return f * pmath::exp_negative(-r * inv_d) / r; }
};

}  // namespace boidloop
