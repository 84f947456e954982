#pragma once
// Params: every input of the model, in the paper's dimensionless groups (units R = v0 = M_boids =
// 1, so t_R = 1). Nothing here is derived; see model.hpp for m_boid, m_node, delta_s, k_s.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace boidloop {

enum class Start { rotating, still };
enum class Integrator { semi_implicit, explicit_euler };
/// The arithmetic of the boid-boid pair terms: IEEE double throughout (the reference), or each
/// pair's force in single precision with every boid's total in double (docs/performance.md).
enum class PairPrecision { double_precision, mixed };

struct Params {
  // [model] -- Table I with the default series values of Table II.
  int n_boids = 400;         // N_boids
  int n_nodes = 150;         // N_nodes
  double mass_ratio = 10.0;  // M_nodes / M_boids
  double alpha_align = 3.0;  // alpha_align t_R, Eq. (5)
  double d_align = 0.2;      // d_align / R, Eq. (7)
  double u_repel = 0.1;      // U_repel / v0^2, Eq. (4)
  double d_repel = 0.1;      // d_repel / R, Eq. (4)
  double alpha_bend = 1e-3;  // alpha_bend / (M_boids v0^2 R), Eq. (15)
  double gamma_damp = 0.1;   // gamma_damp t_R, Eq. (19)
  double k_spring = 2e4;     // k_s t_R^2 / m_node, Eq. (18)
  double f_interact = 1.5;   // F_interact R / (M_boids v0^2), Eq. (20)
  double d_interact = 0.02;  // d_interact / R, Eq. (20)

  // [run]
  double dt = 0.005;    // dt / t_R
  double t_max = 50.0;  // t_max / t_R
  Integrator integrator = Integrator::semi_implicit;
  PairPrecision pair_precision = PairPrecision::double_precision;
  Start start = Start::rotating;  // Appendix A1
  double init_radius = 0.9;       // boids start uniform in inner_radius < r < init_radius
  double inner_radius = 0.0;      // 0.5 gives the annulus of the authors' JS code
  std::uint64_t seed = 1;         // counter-based generator key (rng.hpp)
  int sample_every = 10;          // steps between time-series samples
  int gsd_every = 100;            // steps between trajectory frames; 0: no trajectory

  // [analysis] -- time averages and the state classifier (analysis/classify.hpp); defaults
  // calibrated in docs/classification.md.
  double window = 10.0;                 // time averages over the last `window` t_R
  double border_band = 0.1;             // R; "near the boundary" for border_fraction
  double bullet_dispersion = 0.1;       // v0; bullet below this velocity dispersion ...
  double bullet_polarization = 0.4;     // ... and above this polarization
  double circulating_tangential = 0.2;  // v0; circulating above this |mean tangential velocity|
  double circulating_border = 0.25;     // ... with more than this fraction of boids at the loop
  double circle_max = 0.02;             // circle if every A_m/A_0 (m >= 2) is below this
  double sprocket_min = 0.07;           // sprocket if the dominant m >= 3 has A_m/A_0 above this
  double sprocket_dominance = 1.5;      // ... and is this many times the second largest
  double rotating_tangential = 0.03;    // v0; the boundary rotates above this
  bool operator==(const Params&) const = default;
};

/// How a config key is typed in a file.
enum class KeyType { integer, real, choice };

/// One config key: where it lives, what it means, its allowed range. The io/ layer parses with this
/// table, `boidloop info` and the README print it, and validate() enforces it.
struct KeySpec {
  std::string_view name;     // e.g. "d_align"
  std::string_view table;    // "model" or "run"
  std::string_view symbol;   // paper symbol or group, e.g. "d_align/R"
  std::string_view meaning;  // one line
  KeyType type;
  double min;  // allowed range (integer and real keys)
  double max;
  bool min_inclusive;
  std::string_view choices;  // "rotating|still" for choice keys
};

/// The table of every key, in file order.
std::span<const KeySpec> key_specs();

/// The spec of `name`, or nullptr.
const KeySpec* find_key(std::string_view name);

/// The key's value in `p`, as a double (integers exactly, choices as their index).
double get_number(const Params& p, std::string_view name);

/// The key's value in `p` as text, as a config file would spell it.
std::string get_text(const Params& p, std::string_view name);

/// Sets the key from a number; returns an error message naming key, value and range, or nothing.
std::optional<std::string> set_number(Params& p, std::string_view name, double value);

/// Sets a choice key ("start", "integrator", "pair_precision") from its spelling; error message or
/// nothing.
std::optional<std::string> set_choice(Params& p, std::string_view name, std::string_view value);

/// The first out-of-range value in `p` as "key = value: must be ...", or nothing when all are
/// valid.
std::optional<std::string> validate(const Params& p);

/// The text of a range, e.g. "> 0", "an integer in [5, 10000000]".
std::string describe_range(const KeySpec& spec);

std::string_view to_string(Start s);
std::string_view to_string(Integrator i);
std::string_view to_string(PairPrecision p);

/// The same physics at N boids and fixed boid density: the reference system of `base` (400 boids in
/// a loop of radius R) grown to radius R sqrt(N/400) with unchanged local interactions, expressed
/// in units of the new radius. Lengths and times scale by s = sqrt(400/N); see docs/units.md.
Params similar_at_fixed_density(const Params& base, int n_boids);

}  // namespace boidloop
