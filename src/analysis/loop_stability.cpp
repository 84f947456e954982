#include "analysis/loop_stability.hpp"

#include <cmath>
#include <numbers>

#include "core/model.hpp"

namespace boidloop::theory {

namespace {

constexpr double kPi = std::numbers::pi;

Ring base_ring(const Params& p) {
  const Model m = derive(p);
  Ring r;
  r.n_nodes = m.n_nodes;
  r.delta_s = m.delta_s;
  r.m_node = m.m_node;
  r.k_s = m.k_s;
  r.alpha_bend = m.alpha_bend;
  r.gamma_damp = m.gamma_damp;
  return r;
}

// 16 sin^4(phi/2) R: the size of the bending stencil of Eq. (15) applied to a regular polygon.
double stencil_on_circle(const Ring& r) {
  const double s = std::sin(kPi / r.n_nodes);
  return 16 * s * s * s * s * r.radius;
}

// The sums over j = -2..2 of K_m are written in closed form, so that they keep their digits when
// m phi is small (a long loop at fixed k): sum_j (1, -4, 6, -4, 1)_j e^{i q j phi} = 16
// sin^4(q phi / 2), and e^{i psi} - 1 = 2 i sin(psi/2) e^{i psi/2}.
double stencil_sum(double q_phi) {
  const double s = std::sin(0.5 * q_phi);
  return 16 * s * s * s * s;
}

using Mat2 = std::array<cd, 4>;

// Eq. (15): c (S(m+1) + S(m-1)) / 2 on the diagonal, i c (S(m+1) - S(m-1)) / 2 across.
Mat2 bending_stiffness(const Ring& r, int m) {
  const double phi = 2 * kPi / r.n_nodes;
  const double c = -r.alpha_bend / (r.delta_s * r.delta_s * r.delta_s);
  const double up = stencil_sum((m + 1) * phi), down = stencil_sum((m - 1) * phi);
  const cd diag = 0.5 * c * (up + down), cross = cd(0, 0.5 * c * (up - down));
  return {diag, cross, -cross, diag};
}

// Eq. (18), springs to nodes j = +-1: S_j (B_j e^{i m j phi} - 1), S_j the spring's Jacobian
// (T / L) 1 + (k_s Delta s / L) d d^T along d = (sin(phi/2), -j cos(phi/2)), B_j the turn to
// node j's radial and tangential directions.
Mat2 spring_stiffness(const Ring& r, int m) {
  const double phi = 2 * kPi / r.n_nodes, len = r.spacing();
  const double a = r.tension / len, b = r.k_s * r.delta_s / len;
  Mat2 k{};
  for (int j : {-1, 1}) {
    const double dx = std::sin(0.5 * phi), dy = -j * std::cos(0.5 * phi);
    const double s[4] = {a + b * dx * dx, b * dx * dy, b * dx * dy, a + b * dy * dy};
    const double psi = m * j * phi, sj = std::sin(j * phi), half = std::sin(0.5 * j * phi);
    const cd e = std::polar(1.0, psi);
    const cd diag =
        -2 * half * half * e + cd(0, 2 * std::sin(0.5 * psi)) * std::polar(1.0, 0.5 * psi);
    const cd d[4] = {diag, -sj * e, sj * e, diag};  // B_j e^{i psi} - 1
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 2; ++col)
        k[2 * row + col] += s[2 * row] * d[col] + s[2 * row + 1] * d[2 + col];
  }
  return k;
}

// The follower pressure: (P/2) J (B_1 e^{i m phi} - B_{-1} e^{-i m phi}), J = ((0, 1), (-1, 0)).
Mat2 pressure_stiffness(const Ring& r, int m) {
  const double phi = 2 * kPi / r.n_nodes;
  Mat2 k{};
  for (int j : {-1, 1}) {
    const double c = std::cos(phi), s = j * std::sin(phi);
    const cd e = 0.5 * r.pressure * j * std::polar(1.0, m * j * phi);
    // J B_j = ((s, c), (-c, s)).
    k[0] += s * e, k[1] += c * e, k[2] += -c * e, k[3] += s * e;
  }
  return k;
}

// The eigenvalue kappa of the 2x2 complex k with the smaller modulus first, and their vectors.
struct Eigen2 {
  cd kappa[2];
  std::array<cd, 2> vec[2];
};

std::array<cd, 2> eigenvector(const std::array<cd, 4>& k, cd kappa) {
  // Of the two rows of (K - kappa), the one with the larger entries fixes the vector best.
  const cd r0a = k[0] - kappa, r0b = k[1], r1a = k[2], r1b = k[3] - kappa;
  std::array<cd, 2> v = std::abs(r0a) + std::abs(r0b) >= std::abs(r1a) + std::abs(r1b)
                            ? std::array<cd, 2>{r0b, -r0a}
                            : std::array<cd, 2>{r1b, -r1a};
  const double n = std::sqrt(std::norm(v[0]) + std::norm(v[1]));
  if (n == 0) return kappa == k[0] ? std::array<cd, 2>{1.0, 0.0} : std::array<cd, 2>{0.0, 1.0};
  return {v[0] / n, v[1] / n};
}

Eigen2 eigen(const std::array<cd, 4>& k) {
  const cd half = 0.5 * (k[0] + k[3]), det = k[0] * k[3] - k[1] * k[2];
  cd disc = std::sqrt(half * half - det);
  if ((std::conj(half) * disc).real() < 0) disc = -disc;  // no cancellation in the large root
  const cd big = half + disc, small = big != 0.0 ? det / big : half - disc;
  Eigen2 e{{small, big}, {}};
  for (int i = 0; i < 2; ++i) e.vec[i] = eigenvector(k, e.kappa[i]);
  return e;
}

// The root of m (lambda^2 + gamma lambda) = kappa that travels in direction `dir` (+1 ccw).
cd continuous_root(const Ring& r, cd kappa, int dir) {
  const cd s = std::sqrt(r.gamma_damp * r.gamma_damp + 4.0 * kappa / r.m_node);
  const cd a = 0.5 * (-r.gamma_damp + s), b = 0.5 * (-r.gamma_damp - s);
  return (-a.imag() * dir > -b.imag() * dir) ? a : b;
}

// The root of the semi-implicit Euler map's z^2 - (2 + x - g) z + (1 - g) = 0, x = dt^2 kappa/m
// and g = gamma dt, as lambda = ln(z) / dt, in direction `dir`. The discriminant is written
// 4x + (x - g)^2, which has no cancellation for the small x of the bending branch.
cd map_root(const Ring& r, cd kappa, int dir, double dt) {
  const cd x = dt * dt * kappa / r.m_node;
  const double g = r.gamma_damp * dt;
  const cd s = std::sqrt(4.0 * x + (x - g) * (x - g));
  const cd za = 0.5 * (2.0 + x - g + s), zb = 0.5 * (2.0 + x - g - s);
  const cd la = std::log(za) / dt, lb = std::log(zb) / dt;
  return (-la.imag() * dir > -lb.imag() * dir) ? la : lb;
}

template <class RootOf>
ModeRoots roots(const Ring& ring, int m, const Closure& closure, RootOf root_of) {
  ModeRoots out;
  Root* slots[2][2] = {{&out.bend_ccw, &out.spring_ccw}, {&out.bend_cw, &out.spring_cw}};
  for (int d = 0; d < 2; ++d) {
    const int dir = d == 0 ? 1 : -1;
    const Eigen2 e = eigen(stiffness(ring, m, closure, -closure.delta * dir));
    for (int branch = 0; branch < 2; ++branch)
      *slots[d][branch] = {root_of(e.kappa[branch], dir), e.vec[branch]};
  }
  return out;
}

}  // namespace

double Ring::spacing() const {
  return 2 * radius * std::sin(kPi / n_nodes);
}

Ring free_ring(const Params& p) {
  Ring r = base_ring(p);
  // P = 0: 2 T sin(phi/2) = (alpha/Delta s^3) 16 sin^4(phi/2) R with T = k_s (2 R sin(phi/2) -
  // Delta s), linear in R.
  const double s = std::sin(kPi / r.n_nodes);
  const double ds3 = r.delta_s * r.delta_s * r.delta_s;
  r.radius = r.k_s * r.delta_s / (2 * r.k_s * s + 8 * r.alpha_bend * s * s * s / ds3);
  r.tension = r.k_s * (r.spacing() - r.delta_s);
  return r;
}

namespace {
// The circle whose springs carry r.tension, and the pressure that holds it.
void hold_at_tension(Ring& r) {
  r.radius = (r.delta_s + r.tension / r.k_s) / (2 * std::sin(kPi / r.n_nodes));
  // Radial balance of node 0: springs -2 T sin(phi/2), bending -(alpha/Delta s^3) 16 sin^4(phi/2)
  // R, pressure + P R sin(phi).
  const double ds3 = r.delta_s * r.delta_s * r.delta_s;
  r.pressure =
      (2 * r.tension * std::sin(kPi / r.n_nodes) + r.alpha_bend / ds3 * stencil_on_circle(r)) /
      (r.radius * std::sin(2 * kPi / r.n_nodes));
}
}  // namespace

Ring ring_with_tension(const Params& p, double tension) {
  Ring r = base_ring(p);
  r.tension = tension;
  hold_at_tension(r);
  return r;
}

Ring refined(const Ring& ring, int factor) {
  Ring r = ring;
  const double stretch = ring.k_s * ring.delta_s, mu = ring.line_density();
  r.n_nodes = ring.n_nodes * factor;
  r.delta_s = ring.delta_s / factor;
  r.k_s = stretch / r.delta_s;
  hold_at_tension(r);
  r.m_node = mu * r.spacing();
  return r;
}

std::array<cd, 4> stiffness(const Ring& ring, int m, const Closure& closure, double h) {
  const Mat2 bend = bending_stiffness(ring, m), spring = spring_stiffness(ring, m);
  const Mat2 press = pressure_stiffness(ring, m);
  std::array<cd, 4> k{};
  for (int e = 0; e < 4; ++e) k[e] = bend[e] + spring[e] + press[e];
  const double kw = m / ring.radius;
  k[0] += ring.spacing() * closure.tension * kw * kw * cd(closure.beta, h);
  return k;
}

ModeRoots ring_modes(const Ring& ring, int m, const Closure& closure) {
  return roots(ring, m, closure,
               [&](cd kappa, int dir) { return continuous_root(ring, kappa, dir); });
}

ModeRoots euler_map_modes(const Ring& ring, int m, double dt, const Closure& closure) {
  return roots(ring, m, closure, [&](cd kappa, int dir) { return map_root(ring, kappa, dir, dt); });
}

}  // namespace boidloop::theory
