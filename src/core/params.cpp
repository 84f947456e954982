#include "core/params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/number_text.hpp"
#include "core/params_toml.hpp"

namespace boidloop {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The largest integer below which every integer is an exact double: the seed's upper end.
constexpr double kMaxExactInteger = 9007199254740991.0;

template <class T>
double as_number(T v) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<double>(static_cast<int>(v));
  else
    return static_cast<double>(v);
}

template <auto Member>
double read(const Params& p) {
  return as_number(p.*Member);
}

template <auto Member>
void write(Params& p, double v) {
  using T = std::remove_cvref_t<decltype(p.*Member)>;
  if constexpr (std::is_enum_v<T>)
    p.*Member = static_cast<T>(static_cast<int>(v));
  else
    p.*Member = static_cast<T>(v);
}

// An entry of the table, bound to its member of Params.
template <auto Member>
constexpr KeySpec key(KeySpec s) {
  s.get = &read<Member>;
  s.set = &write<Member>;
  return s;
}

double no_number(const Params&) {
  return std::nan("");
}
void ignore_number(Params&, double) {}

template <auto Member>
const std::string& read_string(const Params& p) {
  return p.*Member;
}

template <auto Member>
void write_string(Params& p, std::string_view v) {
  p.*Member = std::string(v);
}

// A text key bound to its std::string member of Params.
template <auto Member>
constexpr KeySpec text_key(KeySpec s) {
  s.type = KeyType::text;
  s.get = &no_number;
  s.set = &ignore_number;
  s.get_string = &read_string<Member>;
  s.set_string = &write_string<Member>;
  return s;
}

constexpr KeySpec integer(KeySpec s, double min, double max) {
  s.type = KeyType::integer;
  s.min = min;
  s.max = max;
  return s;
}

// A real key in (min, max] (open_min) or [min, max].
constexpr KeySpec real(KeySpec s, double min, bool open_min, double max = kInf) {
  s.type = KeyType::real;
  s.min = min;
  s.min_inclusive = !open_min;
  s.max = max;
  return s;
}

constexpr KeySpec choice(KeySpec s, std::string_view choices) {
  s.type = KeyType::choice;
  s.choices = choices;
  s.min = 0;
  s.max = static_cast<double>(std::count(choices.begin(), choices.end(), '|'));
  return s;
}

constexpr bool kOpen = true;     // the lower end excluded
constexpr bool kClosed = false;  // the lower end included

// The table: every key, in file order. Defaults are the member initialisers of Params.
constexpr std::array kSpecs{
    // [model]: Table I with the default series values of Table II.
    key<&Params::n_boids>(integer({.name = "n_boids",
                                   .table = "model",
                                   .symbol = "N_boids",
                                   .meaning = "number of boids",
                                   .needs_reset = true,
                                   .slider = {10, 10000, true}},
                                  1, 1e7)),
    key<&Params::n_nodes>(integer({.name = "n_nodes",
                                   .table = "model",
                                   .symbol = "N_nodes",
                                   .meaning = "number of boundary nodes",
                                   .needs_reset = true,
                                   .slider = {20, 1000, true}},
                                  5, 1e7)),
    key<&Params::mass_ratio>(real({.name = "mass_ratio",
                                   .table = "model",
                                   .symbol = "M_nodes/M_boids",
                                   .meaning = "boundary to boid mass ratio",
                                   .slider = {0.3, 100, true}},
                                  1e-6, kClosed, 1e6)),
    key<&Params::alpha_align>(real({.name = "alpha_align",
                                    .table = "model",
                                    .symbol = "alpha_align",
                                    .unit = "1/t_R",
                                    .meaning = "alignment and propulsion rate",
                                    .equation = "Eq. (5)",
                                    .slider = {0.1, 30, true}},
                                   0, kClosed, 1e6)),
    key<&Params::d_align>(real({.name = "d_align",
                                .table = "model",
                                .symbol = "d_align",
                                .unit = "R",
                                .meaning = "alignment distance",
                                .equation = "Eq. (7)",
                                .slider = {0.003, 5, true}},
                               1e-6, kClosed, 1e3)),
    key<&Params::u_repel>(real({.name = "u_repel",
                                .table = "model",
                                .symbol = "U_repel",
                                .unit = "v0^2",
                                .meaning = "repulsion strength",
                                .equation = "Eq. (4)",
                                .slider = {0.003, 5, true}},
                               0, kClosed, 1e6)),
    key<&Params::d_repel>(real({.name = "d_repel",
                                .table = "model",
                                .symbol = "d_repel",
                                .unit = "R",
                                .meaning = "repulsion length; cutoff 2 d_repel",
                                .equation = "Eq. (4)",
                                .slider = {0.01, 1, true}},
                               1e-6, kClosed, 10)),
    key<&Params::alpha_bend>(real({.name = "alpha_bend",
                                   .table = "model",
                                   .symbol = "alpha_bend",
                                   .unit = "M_boids v0^2 R",
                                   .meaning = "bending moment",
                                   .equation = "Eq. (15)",
                                   .slider = {1e-5, 1, true}},
                                  0, kClosed, 1e6)),
    key<&Params::gamma_damp>(real({.name = "gamma_damp",
                                   .table = "model",
                                   .symbol = "gamma_damp",
                                   .unit = "1/t_R",
                                   .meaning = "node velocity damping",
                                   .equation = "Eq. (19)",
                                   .slider = {1e-3, 10, true}},
                                  0, kClosed, 1e6)),
    key<&Params::k_spring>(real({.name = "k_spring",
                                 .table = "model",
                                 .symbol = "k_s/m_node",
                                 .unit = "1/t_R^2",
                                 .meaning = "spring constant per node mass",
                                 .equation = "Eq. (18)",
                                 .slider = {100, 1e6, true}},
                                1e-6, kClosed, 1e12)),
    key<&Params::f_interact>(real({.name = "f_interact",
                                   .table = "model",
                                   .symbol = "F_interact",
                                   .unit = "M_boids v0^2/R",
                                   .meaning = "node-boid force strength",
                                   .equation = "Eq. (20)",
                                   .slider = {0.01, 100, true}},
                                  0, kClosed, 1e6)),
    key<&Params::d_interact>(real({.name = "d_interact",
                                   .table = "model",
                                   .symbol = "d_interact",
                                   .unit = "R",
                                   .meaning = "node-boid length; cutoff 3 d_interact",
                                   .equation = "Eq. (20)",
                                   .slider = {0.002, 0.2, true}},
                                  1e-6, kClosed, 10)),
    // [model], extensions beyond the paper (docs/model.md, Extensions): all off by default.
    key<&Params::noise_rot>(real({.name = "noise_rot",
                                  .table = "model",
                                  .symbol = "D_r",
                                  .unit = "1/t_R",
                                  .meaning = "rotational noise: each step turns every boid's "
                                             "velocity by sqrt(2 D_r dt) times a standard normal",
                                  .equation = "docs/model.md, Extensions",
                                  .slider = {0.001, 10, true}},
                                 0, kClosed, 1e6)),
    key<&Params::reverse_rate>(real({.name = "reverse_rate",
                                     .table = "model",
                                     .symbol = "r_rev",
                                     .unit = "1/t_R",
                                     .meaning = "rate of reversals v -> -v, each step with "
                                                "probability 1 - exp(-r_rev dt)",
                                     .equation = "docs/model.md, Extensions",
                                     .slider = {0.001, 10, true}},
                                    0, kClosed, 1e6)),
    key<&Params::align_mode>(
        choice({.name = "align_mode",
                .table = "model",
                .meaning = "alignment sum: polar (the paper) or nematic (a neighbour moving "
                           "against v_i counts with -v_j)",
                .equation = "Eq. (7); docs/model.md, Extensions"},
               "polar|nematic")),
    key<&Params::alpha_cohere>(real({.name = "alpha_cohere",
                                     .table = "model",
                                     .symbol = "alpha_cohere",
                                     .unit = "1/t_R",
                                     .meaning = "cohesion rate: steers towards the mean position "
                                                "of the neighbours within d_cohere; 0: off",
                                     .equation = "docs/model.md, Extensions",
                                     .slider = {0.01, 30, true}},
                                    0, kClosed, 1e6)),
    key<&Params::d_cohere>(real({.name = "d_cohere",
                                 .table = "model",
                                 .symbol = "d_cohere",
                                 .unit = "R",
                                 .meaning = "cohesion distance",
                                 .equation = "docs/model.md, Extensions",
                                 .slider = {0.003, 5, true}},
                                1e-6, kClosed, 1e3)),
    text_key<&Params::alpha_bend_profile>(
        {.name = "alpha_bend_profile",
         .table = "model",
         .meaning = "bending moment along the loop: a factor on alpha_bend at node i, an "
                    "expression in s = i/N_nodes (e.g. \"1 - 0.9*(s < 0.25)\") or a list of "
                    "N_nodes factors >= 0; \"\": uniform",
         .equation = "docs/model.md, Extensions"}),
    text_key<&Params::mass_profile>(
        {.name = "mass_profile",
         .table = "model",
         .meaning = "node mass along the loop: a factor on m_node at node i (expression in s = "
                    "i/N_nodes or list), scaled to mean 1 so that mass_ratio keeps its meaning; "
                    "\"\": uniform",
         .equation = "docs/model.md, Extensions"}),
    text_key<&Params::k_spring_profile>(
        {.name = "k_spring_profile",
         .table = "model",
         .meaning = "spring constant along the loop: a factor on k_s of spring i -> i+1 "
                    "(expression in s = (i + 1/2)/N_nodes or list); \"\": uniform",
         .equation = "docs/model.md, Extensions"}),
    key<&Params::d_self_repel>(real({.name = "d_self_repel",
                                     .table = "model",
                                     .symbol = "d_self",
                                     .unit = "R",
                                     .meaning = "self-repulsion length: nodes at least 3 apart "
                                                "along the loop repel with the law of Eq. (20) "
                                                "within 3 d_self; 0: off",
                                     .equation = "Eq. (20); docs/model.md, Extensions",
                                     .slider = {0.003, 0.2, true}},
                                    0, kClosed, 10)),
    key<&Params::f_self_repel>(real({.name = "f_self_repel",
                                     .table = "model",
                                     .symbol = "F_self",
                                     .unit = "M_boids v0^2/R",
                                     .meaning = "self-repulsion strength",
                                     .equation = "Eq. (20); docs/model.md, Extensions",
                                     .slider = {0.01, 100, true}},
                                    0, kClosed, 1e6)),
    // [run]
    key<&Params::dt>(real({.name = "dt",
                           .table = "run",
                           .symbol = "dt",
                           .unit = "t_R",
                           .meaning = "time step",
                           .slider = {1e-4, 0.02, true}},
                          0, kOpen, 1)),
    key<&Params::t_max>(real({.name = "t_max",
                              .table = "run",
                              .symbol = "t_max",
                              .unit = "t_R",
                              .meaning = "duration; the run takes round(t_max/dt) steps"},
                             0, kClosed, 1e9)),
    key<&Params::integrator>(
        choice({.name = "integrator",
                .table = "run",
                .meaning = "semi_implicit (v then x with the new v) or explicit_euler"},
               "semi_implicit|explicit_euler")),
    key<&Params::pair_precision>(
        choice({.name = "pair_precision",
                .table = "run",
                .meaning = "arithmetic of the boid-boid repel law: double (the reference bits) "
                           "or mixed (single per pair, double sums; faster, bits of its own)"},
               "double|mixed")),
    key<&Params::start>(choice({.name = "start",
                                .table = "run",
                                .meaning = "initial boid velocities: rotating (0.8 v0 "
                                           "counter-clockwise + 0.1 v0 random) or still (0.1 v0 "
                                           "random)",
                                .equation = "Appendix A1",
                                .needs_reset = true},
                               "rotating|still")),
    key<&Params::init_radius>(real({.name = "init_radius",
                                    .table = "run",
                                    .symbol = "r_init",
                                    .unit = "R",
                                    .meaning = "boids start uniform in inner_radius < r < "
                                               "init_radius",
                                    .needs_reset = true,
                                    .slider = {0.05, 1, false}},
                                   0, kOpen, 1)),
    key<&Params::inner_radius>(real({.name = "inner_radius",
                                     .table = "run",
                                     .symbol = "r_inner",
                                     .unit = "R",
                                     .meaning = "inner radius of the starting annulus (0.5: the "
                                                "authors' JS code)",
                                     .needs_reset = true,
                                     .slider = {0, 0.95, false}},
                                    0, kClosed, 1)),
    key<&Params::seed>(integer({.name = "seed",
                                .table = "run",
                                .meaning = "seed of the counter-based generator",
                                .needs_reset = true},
                               0, kMaxExactInteger)),
    key<&Params::sample_every>(integer({.name = "sample_every",
                                        .table = "run",
                                        .unit = "steps",
                                        .meaning = "steps between samples of timeseries.csv"},
                                       1, 1e9)),
    key<&Params::gsd_every>(integer({.name = "gsd_every",
                                     .table = "run",
                                     .unit = "steps",
                                     .meaning = "steps between frames of trajectory.gsd; 0: none"},
                                    0, 1e9)),
    // [analysis]: time averages and the state classifier (analysis/classify.hpp), calibrated in
    // docs/classification.md.
    key<&Params::window>(real({.name = "window",
                               .table = "analysis",
                               .unit = "t_R",
                               .meaning = "time averages and classification over the last window"},
                              0, kOpen, 1e9)),
    key<&Params::border_band>(real({.name = "border_band",
                                    .table = "analysis",
                                    .unit = "R",
                                    .meaning = "band along the loop counted as near the boundary"},
                                   0, kOpen, 10)),
    key<&Params::gas_polarization>(real({.name = "gas_polarization",
                                         .table = "analysis",
                                         .meaning = "gas: polarization below this"},
                                        0, kClosed, 1)),
    key<&Params::bullet_dispersion>(real({.name = "bullet_dispersion",
                                          .table = "analysis",
                                          .unit = "v0",
                                          .meaning = "bullet: velocity dispersion below this"},
                                         0, kOpen, 1e3)),
    key<&Params::bullet_polarization>(real({.name = "bullet_polarization",
                                            .table = "analysis",
                                            .meaning = "bullet: polarization above this"},
                                           0, kClosed, 1)),
    key<&Params::sloshing_polarization>(
        real({.name = "sloshing_polarization",
              .table = "analysis",
              .meaning = "sloshing: polarization above this, not jammed"},
             0, kClosed, 1)),
    key<&Params::circulating_tangential>(
        real({.name = "circulating_tangential",
              .table = "analysis",
              .unit = "v0",
              .meaning = "circulating: |mean tangential boid velocity| above this"},
             0, kClosed, 1e3)),
    key<&Params::circulating_border>(
        real({.name = "circulating_border",
              .table = "analysis",
              .meaning = "circulating: fraction of boids within border_band of the loop above "
                         "this"},
             0, kClosed, 1)),
    key<&Params::circle_max>(real({.name = "circle_max",
                                   .table = "analysis",
                                   .unit = "A_0",
                                   .meaning = "circle: every mode A_m, m >= 2, below this"},
                                  0, kOpen, 1e3)),
    key<&Params::sprocket_min>(real({.name = "sprocket_min",
                                     .table = "analysis",
                                     .unit = "A_0",
                                     .meaning = "sprocket: dominant mode A_m, m >= 3, above this"},
                                    0, kOpen, 1e3)),
    key<&Params::sprocket_dominance>(
        real({.name = "sprocket_dominance",
              .table = "analysis",
              .meaning = "sprocket: dominant mode over the second largest"},
             1, kClosed, 1e6)),
    key<&Params::rotating_tangential>(
        real({.name = "rotating_tangential",
              .table = "analysis",
              .unit = "v0",
              .meaning = "boundary rotating: |mean tangential node velocity| above this"},
             0, kClosed, 1e3)),
};

bool in_range(const KeySpec& s, double v) {
  if (!std::isfinite(v)) return false;
  const bool lo = s.min_inclusive ? v >= s.min : v > s.min;
  const bool hi = s.max_inclusive ? v <= s.max : v < s.max;
  return lo && hi && (s.type == KeyType::real || v == std::floor(v));
}

// A text key's value: short enough, and printable ASCII (no control characters to corrupt a
// config file or a terminal).
bool valid_text(std::string_view v) {
  if (v.size() > kMaxTextValue) return false;
  return std::all_of(v.begin(), v.end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
}

// The shortest text that reads back as the same double.
std::string format_number(double v) {
  return shortest_text(v);
}

}  // namespace

std::span<const KeySpec> key_specs() {
  return kSpecs;
}

const KeySpec* find_key(std::string_view name) {
  for (const auto& s : kSpecs)
    if (s.name == name) return &s;
  return nullptr;
}

std::string describe_range(const KeySpec& s) {
  if (s.type == KeyType::choice) return "one of " + std::string(s.choices);
  if (s.type == KeyType::text)
    return "a text of at most " + std::to_string(kMaxTextValue) + " printable ASCII characters";
  std::ostringstream os;
  if (s.type == KeyType::integer) {
    os << "an integer in [" << static_cast<long long>(s.min) << ", "
       << static_cast<long long>(s.max) << "]";
    return os.str();
  }
  if (!std::isfinite(s.max)) {
    os << (s.min_inclusive ? ">= " : "> ") << format_number(s.min);
    return os.str();
  }
  os << "in " << (s.min_inclusive ? '[' : '(') << format_number(s.min) << ", "
     << format_number(s.max) << (s.max_inclusive ? ']' : ')');
  return os.str();
}

std::string symbol_with_unit(const KeySpec& s) {
  if (s.unit.empty()) return std::string(s.symbol);
  // Appended piece by piece: GCC 12 sees a false overlap in "[" + std::string(...).
  std::string out(s.symbol);
  if (!out.empty()) out += ' ';
  out += '[';
  out += s.unit;
  out += ']';
  return out;
}

std::string meaning_with_equation(const KeySpec& s) {
  if (s.equation.empty()) return std::string(s.meaning);
  return std::string(s.meaning) + ", " + std::string(s.equation);
}

std::string clip_text(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  std::string out(text.substr(0, max));
  out += "... (";
  out += std::to_string(text.size());
  out += " characters)";
  return out;
}

std::string range_error(const KeySpec& s, std::string_view shown_text) {
  const std::string shown = clip_text(shown_text);
  // Every range is of finite numbers; "inf: must be > 0" alone would read as a contradiction.
  // NaN and infinities are named as such.
  const bool infinite =
      shown.find("inf") != std::string_view::npos || shown.find("nan") != std::string_view::npos;
  const bool numeric = s.type == KeyType::integer || s.type == KeyType::real;
  return std::string(s.name) + " = " + shown + ": must be " +
         (infinite && numeric ? "finite and " : "") + describe_range(s);
}

std::string_view choice_text(const KeySpec& spec, int index) {
  std::string_view rest = spec.choices;
  for (int i = 0; !rest.empty(); ++i) {
    const auto bar = rest.find('|');
    if (i == index) return rest.substr(0, bar);
    if (bar == std::string_view::npos) break;
    rest = rest.substr(bar + 1);
  }
  return {};
}

std::vector<std::string_view> choice_list(const KeySpec& spec) {
  std::vector<std::string_view> out;
  if (spec.type != KeyType::choice) return out;
  for (int i = 0; i <= static_cast<int>(spec.max); ++i) out.push_back(choice_text(spec, i));
  return out;
}

std::string_view to_string(Start s) {
  return choice_text(*find_key("start"), static_cast<int>(s));
}

std::string_view to_string(Integrator i) {
  return choice_text(*find_key("integrator"), static_cast<int>(i));
}

std::string_view to_string(PairPrecision p) {
  return choice_text(*find_key("pair_precision"), static_cast<int>(p));
}

std::string_view to_string(AlignMode a) {
  return choice_text(*find_key("align_mode"), static_cast<int>(a));
}

double get_number(const Params& p, std::string_view name) {
  const KeySpec* s = find_key(name);
  return s == nullptr ? std::nan("") : s->get(p);
}

std::string get_text(const Params& p, const KeySpec& s) {
  if (s.type == KeyType::text) return s.get_string(p);
  const double v = s.get(p);
  switch (s.type) {
    case KeyType::integer:
      return std::to_string(static_cast<long long>(v));
    case KeyType::choice:
      return std::string(choice_text(s, static_cast<int>(v)));
    case KeyType::real:
    case KeyType::text:
      break;
  }
  return format_number(v);
}

std::string get_text(const Params& p, std::string_view name) {
  const KeySpec* s = find_key(name);
  return s == nullptr ? std::string() : get_text(p, *s);
}

std::optional<std::string> set_number(Params& p, std::string_view name, double value) {
  const KeySpec* s = find_key(name);
  if (s == nullptr) return "unknown key '" + std::string(name) + "'";
  if (s->type == KeyType::choice || s->type == KeyType::text)
    return std::string(name) + ": must be " + describe_range(*s) + ", not a number";
  if (!in_range(*s, value)) return range_error(*s, format_number(value));
  s->set(p, value);
  return std::nullopt;
}

std::optional<std::string> set_choice(Params& p, std::string_view name, std::string_view value) {
  const KeySpec* s = find_key(name);
  if (s == nullptr) return "unknown key '" + std::string(name) + "'";
  const std::string quoted = toml_string(value);
  if (s->type != KeyType::choice) return range_error(*s, quoted);
  const std::vector<std::string_view> choices = choice_list(*s);
  const auto it = std::find(choices.begin(), choices.end(), value);
  if (it == choices.end()) return range_error(*s, quoted);
  s->set(p, static_cast<double>(it - choices.begin()));
  return std::nullopt;
}

std::optional<std::string> set_text(Params& p, std::string_view name, std::string_view value) {
  const KeySpec* s = find_key(name);
  if (s == nullptr) return "unknown key '" + std::string(name) + "'";
  if (s->type != KeyType::text) return range_error(*s, toml_string(value));
  if (!valid_text(value)) return range_error(*s, toml_string(value));
  s->set_string(p, value);
  return std::nullopt;
}

std::optional<std::string> validate(const Params& p) {
  for (const auto& s : kSpecs) {
    if (s.type == KeyType::choice) continue;  // an enum holds only its choices
    if (s.type == KeyType::text) {
      if (!valid_text(s.get_string(p))) return range_error(s, toml_string(s.get_string(p)));
      continue;
    }
    if (!in_range(s, s.get(p))) return range_error(s, get_text(p, s));
  }
  // Steps are counted in 64-bit integers; 1e12 steps is far beyond any run and far inside them.
  if (!(p.t_max / p.dt <= 1e12))
    return "t_max/dt = " + format_number(p.t_max / p.dt) +
           " steps (t_max = " + format_number(p.t_max) + ", dt = " + format_number(p.dt) +
           "): must be <= 1e12";
  if (p.inner_radius >= p.init_radius)
    return "inner_radius = " + format_number(p.inner_radius) +
           ": must be < init_radius = " + format_number(p.init_radius);
  return std::nullopt;
}

Params similar_at_fixed_density(const Params& base, int n_boids) {
  // Units of the grown system: length R' = R/s, mass M' = M/s^2 (boid mass is kept), time R'/v0.
  const double s = std::sqrt(static_cast<double>(base.n_boids) / n_boids);
  Params p = base;
  p.n_boids = n_boids;
  p.n_nodes = static_cast<int>(std::lround(base.n_nodes / s));
  p.mass_ratio = base.mass_ratio * s;
  p.alpha_align = base.alpha_align / s;
  p.d_align = base.d_align * s;
  p.d_repel = base.d_repel * s;
  p.d_interact = base.d_interact * s;
  p.noise_rot = base.noise_rot / s;  // rates, like alpha_align
  p.reverse_rate = base.reverse_rate / s;
  p.alpha_cohere = base.alpha_cohere / s;
  p.d_cohere = base.d_cohere * s;
  p.d_self_repel = base.d_self_repel * s;
  p.f_self_repel = base.f_self_repel * s;  // a force, like f_interact
  p.alpha_bend = base.alpha_bend * s * s * s;
  p.gamma_damp = base.gamma_damp / s;
  p.k_spring = base.k_spring / (s * s);
  p.f_interact = base.f_interact * s;
  p.dt = base.dt * s;
  p.t_max = base.t_max * s;
  return p;
}

}  // namespace boidloop
