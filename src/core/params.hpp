#pragma once
// Params: every input of the model, in the paper's dimensionless groups (units R = v0 = M_boids =
// 1, so t_R = 1). Nothing here is derived; see model.hpp for m_boid, m_node, delta_s, k_s.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace boidloop {

enum class Start { rotating, still };
enum class Integrator { semi_implicit, explicit_euler };
/// The arithmetic of the boid-boid pair terms: IEEE double throughout (the reference), or each
/// pair's force in single precision with every boid's total in double (docs/performance.md).
enum class PairPrecision { double_precision, mixed };
/// Whose velocities the alignment sum of Eq. (7) adds: polar (as they are, the paper) or nematic
/// (each neighbour's turned to the side of v_i: docs/model.md, Extensions).
enum class AlignMode { polar, nematic };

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
  // Extensions beyond the paper (docs/model.md, Extensions); every one off by default.
  double noise_rot = 0.0;                   // D_r t_R: rotational diffusion of each velocity
  double reverse_rate = 0.0;                // t_R^-1: rate of reversals v -> -v
  AlignMode align_mode = AlignMode::polar;  // the sign of each neighbour's v in Eq. (7)
  double alpha_cohere = 0.0;                // alpha_cohere t_R: cohesion rate
  double d_cohere = 0.2;                    // d_cohere / R: cohesion distance
  // Factors along the loop (docs/model.md, Extensions): "" is uniform; else an expression in the
  // arc fraction s, or a list of one factor per node (per spring). Evaluated above core
  // (io/loop_profile.hpp) into the LoopProfile that Simulation takes.
  std::string alpha_bend_profile;  // factor on alpha_bend at node i, s = i/N_nodes
  std::string mass_profile;        // factor on m_node at node i, normalised to mean 1
  std::string k_spring_profile;    // factor on k_s of spring i -> i+1, s = (i + 1/2)/N_nodes
  double d_self_repel = 0.0;       // d / R: node-node self-repulsion length; 0: off
  double f_self_repel = 1.5;       // F R / (M_boids v0^2): its strength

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
  double gas_polarization = 0.3;        // gas below this polarization
  double bullet_dispersion = 0.2;       // v0; bullet below this velocity dispersion ...
  double bullet_polarization = 0.4;     // ... and above this polarization
  double sloshing_polarization = 0.5;   // sloshing above this polarization, not jammed
  double circulating_tangential = 0.2;  // v0; circulating above this |mean tangential velocity|
  double circulating_border = 0.25;     // ... with more than this fraction of boids at the loop
  double circle_max = 0.02;             // circle if every A_m/A_0 (m >= 2) is below this
  double sprocket_min = 0.07;           // sprocket if the dominant m >= 3 has A_m/A_0 above this
  double sprocket_dominance = 1.5;      // ... and is this many times the second largest
  double rotating_tangential = 0.03;    // v0; the boundary rotates above this
  bool operator==(const Params&) const = default;
};

/// How a config key is typed in a file.
enum class KeyType { integer, real, choice, text };

/// The longest value of a text key, in characters.
inline constexpr std::size_t kMaxTextValue = 1000000;

/// The tables of a config file, in file order.
inline constexpr std::array<std::string_view, 3> kParamTables{"model", "run", "analysis"};

/// Where the viewer's slider of a key runs (logarithmic where it spans decades); lo == hi: none.
struct SliderRange {
  double lo = 0;
  double hi = 0;
  bool log = false;
};

/// One config key, the only description of it: every surface (config files, --set, sweep files,
/// the TOML writer, `boidloop info` and its JSON Schema, summary.json, Python, the viewer) reads
/// the key from this entry, so that a new key is one member of Params and one entry in the table.
struct KeySpec {
  std::string_view name{};      // e.g. "d_align", as in the paper
  std::string_view table{};     // one of kParamTables
  std::string_view symbol{};    // the paper's symbol, e.g. "d_align" ("" when the paper has none)
  std::string_view unit{};      // the unit the value is given in, e.g. "R" ("" when a pure number)
  std::string_view meaning{};   // one line
  std::string_view equation{};  // the paper's equation, e.g. "Eq. (7)", or ""
  KeyType type = KeyType::real;
  double min = 0;  // allowed range of integer and real keys
  double max = 0;
  bool min_inclusive = true;
  bool max_inclusive = true;
  std::string_view choices{};  // "rotating|still": the spellings, in the order of the enum's values
  bool needs_reset = false;    // sizes and the start: a running simulation cannot take a new value
  SliderRange slider{};
  // The member of Params: as a double (integers exactly, a choice as its index), and set from one
  // that is already in range.
  // A text key reads NaN and ignores a number; its value goes through these.
  double (*get)(const Params&) = nullptr;
  void (*set)(Params&, double) = nullptr;
  const std::string& (*get_string)(const Params&) = nullptr;  // text keys only
  void (*set_string)(Params&, std::string_view) = nullptr;    // text keys only
};

/// The table of every key, in file order.
std::span<const KeySpec> key_specs();

/// The spec of `name`, or nullptr.
const KeySpec* find_key(std::string_view name);

/// The key's value in `p`, as a double (integers exactly, choices as their index); NaN for an
/// unknown key.
double get_number(const Params& p, std::string_view name);

/// The key's value in `p` as text, as a config file would spell it (a choice or a text key without
/// quotes).
std::string get_text(const Params& p, std::string_view name);
std::string get_text(const Params& p, const KeySpec& spec);

/// Sets the key from a number; returns an error message naming key, value and range, or nothing.
std::optional<std::string> set_number(Params& p, std::string_view name, double value);

/// Sets a choice key from its spelling; error message or nothing.
std::optional<std::string> set_choice(Params& p, std::string_view name, std::string_view value);

/// Sets a text key; error message (too long, not printable, not a text key) or nothing. What the
/// text means is checked where it is evaluated (io/loop_profile.hpp).
std::optional<std::string> set_text(Params& p, std::string_view name, std::string_view value);

/// The spelling of a choice key's value `index` ("" when out of range).
std::string_view choice_text(const KeySpec& spec, int index);

/// Every spelling of a choice key, in the order of its enum's values (none for other keys).
std::vector<std::string_view> choice_list(const KeySpec& spec);

/// `text` as an error message quotes a value or a name: whole up to `max` characters, else its
/// first `max` and "... (N characters)", so that a megabyte of bad input is not echoed back.
std::string clip_text(std::string_view text, std::size_t max = 80);

/// The message for `shown` (the value as the user wrote it) out of the key's range:
/// "key = shown: must be <range>". Every surface reports a bad value with it.
std::string range_error(const KeySpec& spec, std::string_view shown);

/// The first out-of-range value in `p` as "key = value: must be ...", or nothing when all are
/// valid.
std::optional<std::string> validate(const Params& p);

/// The text of a range, e.g. "> 0", "an integer in [5, 10000000]", "one of rotating|still".
std::string describe_range(const KeySpec& spec);

/// "d_align [R]", "N_boids", "" (the symbol with its unit, as comments and tables show it).
std::string symbol_with_unit(const KeySpec& spec);

/// "alignment distance, Eq. (7)": the meaning with the equation.
std::string meaning_with_equation(const KeySpec& spec);

std::string_view to_string(Start s);
std::string_view to_string(Integrator i);
std::string_view to_string(PairPrecision p);
std::string_view to_string(AlignMode a);

/// The same physics at N boids and fixed boid density: the reference system of `base` (400 boids in
/// a loop of radius R) grown to radius R sqrt(N/400) with unchanged local interactions, expressed
/// in units of the new radius. Lengths and times scale by s = sqrt(400/N); see docs/model.md,
/// "Fixed density".
Params similar_at_fixed_density(const Params& base, int n_boids);

}  // namespace boidloop
