#include "core/model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace boidloop {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The highest boundary frequencies: the zig-zag mode k = pi/Delta s, where a spring chain has
// omega^2 = 4 k_s/m_node and the five-point stencil of Eq. (15) has eigenvalue 16/Delta s^4.
// Along a varying loop, the same with the lightest node, the stiffest spring and the largest
// alpha_i: bounds, since each row of the stiffness over the mass sums to at most these.
double omega2_springs(const Model& m) {
  return 4.0 * m.k_s_max() / m.m_node_min();
}
double omega2_bending(const Model& m) {
  return 16.0 * m.alpha_bend_max() / (m.m_node_min() * m.delta_s * m.delta_s * m.delta_s);
}

// Node-boid stiffness is largest at contact: d/dr of F e^{-r/d} is F/d at r = 0, acting on the
// reduced mass of the pair.
double omega2_interact(const Model& m) {
  const double reduced = m.m_boid * m.m_node_min() / (m.m_boid + m.m_node_min());
  return m.f_interact / m.d_interact / reduced;
}

// Node-node self-repulsion: F_self/d_self at contact, on the reduced mass of two nodes.
double omega2_self_repel(const Model& m) {
  return m.self_repulsion() ? m.f_self_repel / m.d_self_repel / (0.5 * m.m_node_min()) : 0.0;
}

// The largest dt at which an oscillator of frequency^2 `w2` and damping rate `gamma` does not grow.
// Semi-implicit Euler: omega dt < 2. Explicit Euler: |1 + lambda dt| < 1 with
// lambda = -gamma/2 +- i omega, i.e. dt < gamma / (omega^2 + gamma^2/4); zero when undamped.
double stable_dt(Integrator integ, double w2, double gamma) {
  if (w2 <= 0) return kInf;
  if (integ == Integrator::semi_implicit) return 2.0 / std::sqrt(w2);
  return gamma / (w2 + 0.25 * gamma * gamma);
}

// The same for the semi-implicit scheme with the damping included: v' = v - dt (w^2 x + gamma v),
// x' = x + dt v' has the characteristic polynomial z^2 - (2 - gamma dt - w^2 dt^2) z + 1 - gamma
// dt, whose roots stay inside the unit circle while w^2 dt^2 + 2 gamma dt < 4 (and gamma dt < 2,
// implied): dt < (sqrt(gamma^2 + 4 w^2) - gamma) / w^2 = 4 / (sqrt(gamma^2 + 4 w^2) + gamma),
// which is 2/omega without damping.
double damped_stable_dt(Integrator integ, double w2, double gamma) {
  if (integ != Integrator::semi_implicit || gamma <= 0 || w2 <= 0)
    return stable_dt(integ, w2, gamma);
  return 4.0 / (std::sqrt(gamma * gamma + 4 * w2) + gamma);  // no cancellation at large gamma
}

Constraint make(std::string id, std::string description, double value, double limit, bool upper,
                Severity severity) {
  const bool ok = upper ? value < limit : value >= limit;
  return {std::move(id), std::move(description), value, limit, upper, severity, ok};
}

// Whether every factor is the first (a uniform profile, which folds into the scalar).
bool uniform(const std::vector<double>& f) {
  for (double x : f)
    if (x != f.front()) return false;
  return true;
}

double largest(const std::vector<double>& v, double otherwise) {
  return v.empty() ? otherwise : *std::max_element(v.begin(), v.end());
}

// The per-node arrays of a loop whose factors vary: alpha_i, m_i (the mass factors scaled to
// mean 1), k_s,i. A uniform list becomes its scalar times the factor, so that a profile of ones
// gives the bits of none.
void apply_profile(const LoopProfile& f, Model& m) {
  const std::size_t n = static_cast<std::size_t>(m.n_nodes);
  const bool bend = !f.bend.empty() && !uniform(f.bend);
  const bool mass = !f.mass.empty() && !uniform(f.mass);
  const bool spring = !f.spring.empty() && !uniform(f.spring);
  if (!f.bend.empty() && !bend) m.alpha_bend *= f.bend.front();
  if (!f.spring.empty() && !spring) m.k_s *= f.spring.front();
  if (!bend && !mass && !spring) return;
  m.alpha_node.assign(n, m.alpha_bend);
  m.m_nodes.assign(n, m.m_node);
  m.k_s_spring.assign(n, m.k_s);
  double mean = 0;
  if (mass) {
    for (double x : f.mass) mean += x;
    mean /= static_cast<double>(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (bend) m.alpha_node[i] = m.alpha_bend * f.bend[i];
    if (mass) m.m_nodes[i] = m.m_node * (f.mass[i] / mean);
    if (spring) m.k_s_spring[i] = m.k_s * f.spring[i];
  }
}

}  // namespace

double Model::m_node_min() const {
  return m_nodes.empty() ? m_node : *std::min_element(m_nodes.begin(), m_nodes.end());
}
double Model::k_s_max() const {
  return largest(k_s_spring, k_s);
}
double Model::alpha_bend_max() const {
  return largest(alpha_node, alpha_bend);
}

Model derive(const Params& p, const LoopProfile& f) {
  Model m;
  m.n_boids = p.n_boids;
  m.n_nodes = p.n_nodes;
  m.m_boid = 1.0 / p.n_boids;
  m.m_node = p.mass_ratio / p.n_nodes;
  m.delta_s = kTwoPi / p.n_nodes;
  m.k_s = p.k_spring * m.m_node;
  m.alpha_align = p.alpha_align;
  m.d_align = p.d_align;
  m.u_repel = p.u_repel;
  m.d_repel = p.d_repel;
  m.alpha_bend = p.alpha_bend;
  m.gamma_damp = p.gamma_damp;
  m.f_interact = p.f_interact;
  m.d_interact = p.d_interact;
  m.noise_rot = p.noise_rot;
  m.reverse_rate = p.reverse_rate;
  m.align_mode = p.align_mode;
  m.alpha_cohere = p.alpha_cohere;
  m.d_cohere = p.d_cohere;
  m.d_self_repel = p.d_self_repel;
  m.f_self_repel = p.f_self_repel;
  m.seed = p.seed;
  m.dt = p.dt;
  m.integrator = p.integrator;
  m.pair_precision = p.pair_precision;
  apply_profile(f, m);
  return m;
}

double tension(const Params&) {
  return 1.0 / kTwoPi;
}
double line_density(const Params& p) {
  return p.mass_ratio / kTwoPi;
}
double compression_speed(const Params& p) {
  return std::sqrt(p.k_spring) * kTwoPi / p.n_nodes;
}

std::vector<Constraint> check(const Params& p, const LoopProfile& f) {
  const Model m = derive(p, f);
  const double dt = p.dt;
  const Integrator integ = p.integrator;
  const std::string scheme =
      integ == Integrator::semi_implicit ? "semi-implicit Euler" : "explicit Euler";
  std::vector<Constraint> c;

  const double m_min = m.m_node_min(), alpha_max = m.alpha_bend_max();
  c.push_back(make("A3", "dt < sqrt(m_node/k_s): compression wave crosses a spring", dt,
                   std::sqrt(m_min / m.k_s_max()), true, Severity::soft));
  const double a5 =
      alpha_max > 0 ? std::sqrt(m_min / (alpha_max * m.delta_s)) * m.delta_s * m.delta_s : kInf;
  c.push_back(make("A5", "dt < sqrt(m_node/(alpha_bend Ds)) Ds^2: bending wave at k = 1/Ds", dt, a5,
                   true, Severity::soft));
  const double a6 = std::min(
      {m.delta_s, std::sqrt(std::numbers::pi / p.n_boids), m.d_repel, m.d_align, m.d_interact});
  c.push_back(make("A6", "dt v0 < min(Ds, sqrt(pi R^2/N_boids), d_repel, d_align, d_interact)", dt,
                   a6, true, Severity::soft));
  // The weakest spring stretches most under the loop's one tension.
  const double k_min =
      m.k_s_spring.empty() ? m.k_s : *std::min_element(m.k_s_spring.begin(), m.k_s_spring.end());
  const double eps_ks = p.n_nodes / (kTwoPi * kTwoPi * k_min);
  c.push_back(make("A8", "eps_ks = M_boids v0^2 N_nodes/((2 pi R)^2 k_s) < 1: springs near rest",
                   eps_ks, 1.0, true, Severity::soft));
  const double a9 = m.d_repel > 0 ? p.u_repel / m.d_repel : 0.0;
  c.push_back(make("A9", "(F_interact/m_boid)(d_interact/Ds) >= U_repel/d_repel: boundary wins",
                   m.f_interact / m.m_boid * m.d_interact / m.delta_s, a9, false, Severity::soft));
  c.push_back(make("A10",
                   "(F_interact/m_boid) dt/v0 <~ 1: a boid moves little per step at the wall",
                   m.f_interact / m.m_boid * dt, 1.0, true, Severity::soft));

  const Model& mm = m;
  c.push_back(make("stab-springs", scheme + ": springs, zig-zag mode omega = 2 sqrt(k_s/m_node)",
                   dt, stable_dt(integ, omega2_springs(mm), m.gamma_damp), true, Severity::hard));
  c.push_back(make("stab-bending",
                   scheme + ": bending, zig-zag mode omega = 4 sqrt(alpha_bend/(m_node Ds^3))", dt,
                   stable_dt(integ, omega2_bending(mm), m.gamma_damp), true, Severity::hard));
  c.push_back(make("stab-boundary", scheme + ": springs, bending and damping together", dt,
                   damped_stable_dt(integ, omega2_springs(mm) + omega2_bending(mm), m.gamma_damp),
                   true, Severity::hard));
  // A bounce off the wall is transient, so its limit is the oscillator bound of either scheme.
  c.push_back(make(
      "stab-interact", "node-boid contact stiffness F_interact/d_interact on the reduced mass", dt,
      stable_dt(Integrator::semi_implicit, omega2_interact(mm), 0.0), true, Severity::hard));
  c.push_back(make("stab-self-repel",
                   "node-node contact stiffness f_self_repel/d_self_repel on the reduced mass", dt,
                   stable_dt(Integrator::semi_implicit, omega2_self_repel(mm), 0.0), true,
                   Severity::hard));
  c.push_back(make("stab-align", "velocity relaxation alpha_align dt < 2", dt,
                   m.alpha_align > 0 ? 2.0 / m.alpha_align : kInf, true, Severity::hard));
  // Cohesion relaxes v towards v0 c_hat at rate alpha_cohere, as alignment does towards w_hat.
  c.push_back(make("stab-cohere", "cohesion relaxation alpha_cohere dt < 2", dt,
                   m.alpha_cohere > 0 ? 2.0 / m.alpha_cohere : kInf, true, Severity::hard));
  // u <- (1 - gamma dt) u in either scheme: the loop's rigid motions, which no spring holds.
  c.push_back(make("stab-damping", "node velocity damping gamma_damp dt < 2", dt,
                   m.gamma_damp > 0 ? 2.0 / m.gamma_damp : kInf, true, Severity::hard));
  return c;
}

double max_stable_dt(const Params& p, const LoopProfile& f) {
  double limit = kInf;
  for (const auto& c : check(p, f))
    if (c.severity == Severity::hard) limit = std::min(limit, c.limit);
  return limit;
}

}  // namespace boidloop
