#pragma once
// Model: the constants a step needs, derived once from Params (docs/model.md, "Units and
// parameters").

#include <cstdint>
#include <string>
#include <vector>

#include "core/loop_profile.hpp"
#include "core/params.hpp"

namespace boidloop {

struct Model {
  int n_boids = 0;
  int n_nodes = 0;
  double m_boid = 0;       // M_boids / N_boids = 1 / N_boids
  double m_node = 0;       // M_nodes / N_nodes = mass_ratio / N_nodes
  double delta_s = 0;      // 2 pi R / N_nodes: spring rest length and the Delta s of Eq. (15)
  double k_s = 0;          // k_spring * m_node: the spring constant scales with node mass
  double alpha_align = 0;  // 1/t_R
  double d_align = 0;
  double u_repel = 0;
  double d_repel = 0;
  double alpha_bend = 0;
  double gamma_damp = 0;
  double f_interact = 0;
  double d_interact = 0;
  // Extensions (docs/model.md, Extensions).
  double noise_rot = 0;     // D_r: rotational diffusion, in the integrator
  double reverse_rate = 0;  // reversals per t_R, in the integrator
  AlignMode align_mode = AlignMode::polar;
  double alpha_cohere = 0;  // 0: no cohesion
  double d_cohere = 0;
  double d_self_repel = 0;  // 0: no self-repulsion
  double f_self_repel = 0;
  // The loop along its length (LoopProfile): all three filled, one entry per node, where any
  // profile varies; all empty where none does (a uniform factor folds into alpha_bend, k_s).
  std::vector<double> alpha_node;  // alpha_i = alpha_bend f_bend(s_i)
  std::vector<double> m_nodes;     // m_i = m_node f_mass(s_i), mean m_node
  std::vector<double> k_s_spring;  // k_s,i of spring i -> i+1
  std::uint64_t seed = 0;          // the noise draws of a step (integrator.hpp)
  double dt = 0;
  Integrator integrator = Integrator::semi_implicit;
  PairPrecision pair_precision = PairPrecision::double_precision;

  // Cutoffs, all strict (r < cutoff).
  double cut_repel() const { return 2.0 * d_repel; }        // Eq. (4)
  double cut_interact() const { return 3.0 * d_interact; }  // Eq. (20)
  double cut_boid() const { return d_align > cut_repel() ? d_align : cut_repel(); }
  bool cohesion() const { return alpha_cohere > 0; }
  bool self_repulsion() const { return d_self_repel > 0 && f_self_repel > 0; }
  double cut_self_repel() const { return 3.0 * d_self_repel; }  // Eq. (20)'s cutoff
  /// What the grid's pair search must reach: cut_boid(), and d_cohere where cohesion is on.
  double cut_grid() const { return cohesion() && d_cohere > cut_boid() ? d_cohere : cut_boid(); }
  /// Whether the loop varies along its length (the per-node arrays are filled).
  bool profiled() const { return !m_nodes.empty(); }
  /// The extremes the stability limits use: the lightest node, the stiffest spring, the largest
  /// bending moment.
  double m_node_min() const;
  double k_s_max() const;
  double alpha_bend_max() const;
  /// Whether the integrator turns or reverses velocities.
  bool velocity_noise() const { return noise_rot > 0 || reverse_rate > 0; }
};

/// The derived constants of `p` with the loop's factors `f`. `p` must be valid (validate(p)
/// empty) and `f` go with it (check_profile(p, f) empty).
Model derive(const Params& p, const LoopProfile& f = {});

enum class Severity {
  hard,  // breaking it makes the integrator unstable: `run` refuses
  soft,  // a constraint of the paper (Appendix A3-A5): `run` warns
};

/// One constraint: the quantity, the limit it must stay under (or over), and the verdict.
struct Constraint {
  std::string id;           // "A3", "A5", ..., "stab-boundary", ...
  std::string description;  // what it says, with the symbols
  double value;             // the quantity compared (left-hand side)
  double limit;             // the bound
  bool upper;               // true: value must be < limit; false: value must be >= limit
  Severity severity;
  bool ok;
};

/// Every constraint of the Appendix (A3, A5, A6, A8, A9, A10) and the stability limits of the
/// chosen integrator (boundary springs and bending, node-boid stiffness), for the loop's factors
/// `f` (the lightest node, the stiffest spring, the largest alpha_i).
std::vector<Constraint> check(const Params& p, const LoopProfile& f = {});

/// The largest stable dt of the chosen integrator (the minimum of its hard limits).
double max_stable_dt(const Params& p, const LoopProfile& f = {});

/// Boundary quantities of Appendix A2, A4 and A7.
double tension(const Params& p);            // T = M_boids v0^2 / (2 pi R), Eq. (A7)
double line_density(const Params& p);       // mu = M_nodes / (2 pi R)
double compression_speed(const Params& p);  // v_c = sqrt(k_s/m_node) Delta s, Eq. (A2)

}  // namespace boidloop
