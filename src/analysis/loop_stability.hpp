#pragma once
// The linear stability of the discrete loop (Sec. III C, without the continuum limit): the ring of
// N nodes about its circle, with the bending stencil of Eq. (15), the springs of Eq. (18), the node
// mass, the damping of Eq. (19) and the tension its springs carry, plus a swim-pressure closure
//   p_m = T k^2 (beta - i delta sgn(omega)) w_m,   k = m / R,
// (pressure_response.hpp: delta > 0 feeds a wave whichever way it travels; beta and delta are
// Eqs. 23 and 28). Node j at angle theta_j = 2 pi j / N moves by (a r_j + b t_j) e^{i m theta_j}
// e^{lambda t} (r_j, t_j the radial and tangential unit vectors): the ring's symmetry leaves one
// 2x2 stiffness K_m per mode, from the exact Jacobian of the forces at the circle, and
//   m_node (lambda^2 + gamma_damp lambda) = kappa,
// kappa an eigenvalue of K_m. Its two eigenvalues are the bending branch (the small |kappa|,
// nearly radial) and the spring branch (nearly tangential), each with a counter-clockwise root
// (omega = -Im lambda > 0) and a clockwise one.
//
// A ring under tension T > 0 is not in equilibrium by itself: the boids' mean pressure holds it.
// That pressure is taken as a follower load, P along the normal of the chord from node j-1 to
// j+1 (the force (P/2) J (x_{j+1} - x_{j-1}), J the quarter turn to the outside), so that it
// turns with the segments as a gas pressure would; its size balances the ring. The boid-free
// loop has P = 0 and its own radius, where the springs' small compression balances the
// polygon's bending force.
//
// The semi-implicit Euler map of the integrator (v += dt F/m, then x += dt v) has, per kappa,
//   z^2 - (2 + dt^2 kappa/m - gamma dt) z + (1 - gamma dt) = 0,
// whose lambda = ln(z) / dt differs from the continuous root by O((omega dt)^2).

#include <array>
#include <complex>

#include "core/params.hpp"

namespace boidloop::theory {

using cd = std::complex<double>;

/// The discrete ring about its circle.
struct Ring {
  int n_nodes = 0;
  double radius = 1;       // R of the circle through the nodes
  double delta_s = 0;      // spring rest length and the Delta s of Eq. (15)
  double m_node = 0;       // node mass
  double k_s = 0;          // spring constant
  double alpha_bend = 0;   // Eq. (15)
  double gamma_damp = 0;   // Eq. (19)
  double tension = 0;      // k_s (L - delta_s), L the node spacing
  double pressure = 0;     // the outward follower pressure that balances the ring
  double spacing() const;  // L = 2 R sin(pi / N)
  double line_density() const { return m_node / spacing(); }
};

/// The boid-free loop of `p` in its equilibrium (P = 0).
Ring free_ring(const Params& p);

/// The loop of `p` on the circle whose springs carry `tension`, held by the pressure it needs.
Ring ring_with_tension(const Params& p, double tension);

/// The same loop with `factor` times the nodes at the same line density, stretch stiffness
/// k_s Delta s, bending modulus and tension, held by the pressure it needs: towards the continuum
/// ring as the factor grows.
Ring refined(const Ring& ring, int factor);

/// The swim-pressure closure: p_m = tension k^2 (beta - i delta sgn(omega)) w_m.
struct Closure {
  double beta = 0, delta = 0;
  double tension = 0;  // the T of the closure (the measured tension, say)
};

/// One root: e^{lambda t}, and the shape (a, b) of the displacement, radial and tangential.
struct Root {
  cd lambda;
  std::array<cd, 2> shape{};
  double omega() const { return -lambda.imag(); }  // > 0: counter-clockwise
  double growth() const { return lambda.real(); }
};

struct ModeRoots {
  Root bend_ccw, bend_cw, spring_ccw, spring_cw;
};

/// K_m: the force on node 0 (radial, tangential) per displacement (a, b), the closure's h =
/// -delta sgn(omega) given, so K_m (row-major: K_rr, K_rt, K_tr, K_tt).
std::array<cd, 4> stiffness(const Ring& ring, int m, const Closure& closure, double h);

/// The four roots of mode m in continuous time.
ModeRoots ring_modes(const Ring& ring, int m, const Closure& closure = {});

/// The four roots of mode m of the semi-implicit Euler map with step dt, lambda = ln(z) / dt.
ModeRoots euler_map_modes(const Ring& ring, int m, double dt, const Closure& closure = {});

}  // namespace boidloop::theory
