#include "core/params.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/number_text.hpp"

namespace boidloop {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// name, table, symbol, meaning, type, min, max, min_inclusive, choices
constexpr std::array<KeySpec, 32> kSpecs{{
    {"n_boids", "model", "N_boids", "number of boids", KeyType::integer, 1, 1e7, true, ""},
    {"n_nodes", "model", "N_nodes", "number of boundary nodes", KeyType::integer, 5, 1e7, true, ""},
    {"mass_ratio", "model", "M_nodes/M_boids", "boundary to boid mass ratio", KeyType::real, 0,
     kInf, false, ""},
    {"alpha_align", "model", "alpha_align t_R", "alignment and propulsion rate, Eq. (5)",
     KeyType::real, 0, kInf, true, ""},
    {"d_align", "model", "d_align/R", "alignment distance, Eq. (7)", KeyType::real, 0, kInf, false,
     ""},
    {"u_repel", "model", "U_repel/v0^2", "repulsion strength, Eq. (4)", KeyType::real, 0, kInf,
     true, ""},
    {"d_repel", "model", "d_repel/R", "repulsion length; cutoff 2 d_repel, Eq. (4)", KeyType::real,
     0, kInf, false, ""},
    {"alpha_bend", "model", "alpha_bend/(M_boids v0^2 R)", "bending moment, Eq. (15)",
     KeyType::real, 0, kInf, true, ""},
    {"gamma_damp", "model", "gamma_damp t_R", "node velocity damping, Eq. (19)", KeyType::real, 0,
     kInf, true, ""},
    {"k_spring", "model", "k_s t_R^2/m_node", "spring constant per node mass, Eq. (18)",
     KeyType::real, 0, kInf, false, ""},
    {"f_interact", "model", "F_interact R/(M_boids v0^2)", "node-boid force strength, Eq. (20)",
     KeyType::real, 0, kInf, true, ""},
    {"d_interact", "model", "d_interact/R", "node-boid length; cutoff 3 d_interact, Eq. (20)",
     KeyType::real, 0, kInf, false, ""},
    {"dt", "run", "dt/t_R", "time step", KeyType::real, 0, kInf, false, ""},
    {"t_max", "run", "t_max/t_R", "duration; the run takes round(t_max/dt) steps", KeyType::real, 0,
     1e9, true, ""},
    {"integrator", "run", "-", "semi_implicit (v then x with the new v) or explicit_euler",
     KeyType::choice, 0, 1, true, "semi_implicit|explicit_euler"},
    {"pair_precision", "run", "-",
     "boid-boid pair forces in double, or mixed (single per pair, double sums; faster)",
     KeyType::choice, 0, 1, true, "double|mixed"},
    {"start", "run", "-", "initial boid velocities (Appendix A1)", KeyType::choice, 0, 1, true,
     "rotating|still"},
    {"init_radius", "run", "r/R", "boids start uniform in inner_radius < r < init_radius",
     KeyType::real, 0, 1, false, ""},
    {"inner_radius", "run", "r/R", "inner radius of the starting annulus", KeyType::real, 0, 1,
     true, ""},
    {"seed", "run", "-", "seed of the counter-based generator", KeyType::integer, 0,
     9007199254740991.0, true, ""},
    {"sample_every", "run", "steps", "steps between samples of timeseries.csv", KeyType::integer, 1,
     1e9, true, ""},
    {"gsd_every", "run", "steps", "steps between frames of trajectory.gsd; 0: none",
     KeyType::integer, 0, 1e9, true, ""},
    {"window", "analysis", "t_R", "time averages and classification over the last window",
     KeyType::real, 0, kInf, false, ""},
    {"border_band", "analysis", "R", "band along the loop counted as near the boundary",
     KeyType::real, 0, kInf, false, ""},
    {"bullet_dispersion", "analysis", "v0", "bullet: velocity dispersion below this", KeyType::real,
     0, kInf, false, ""},
    {"bullet_polarization", "analysis", "-", "bullet: polarization above this", KeyType::real, 0, 1,
     true, ""},
    {"circulating_tangential", "analysis", "v0",
     "circulating: |mean tangential boid velocity| above this", KeyType::real, 0, kInf, true, ""},
    {"circulating_border", "analysis", "-",
     "circulating: fraction of boids within border_band of the loop above this", KeyType::real, 0,
     1, true, ""},
    {"circle_max", "analysis", "A_m/A_0", "circle: every mode m >= 2 below this", KeyType::real, 0,
     kInf, false, ""},
    {"sprocket_min", "analysis", "A_m/A_0", "sprocket: dominant mode m >= 3 above this",
     KeyType::real, 0, kInf, false, ""},
    {"sprocket_dominance", "analysis", "-", "sprocket: dominant mode over the second largest",
     KeyType::real, 1, kInf, true, ""},
    {"rotating_tangential", "analysis", "v0",
     "boundary rotating: |mean tangential node velocity| above this", KeyType::real, 0, kInf, true,
     ""},
}};

struct Field {
  std::string_view name;
  double Params::*real = nullptr;
  int Params::*integer = nullptr;
};

// The numeric keys and where they live in Params (choices and seed are handled by name).
constexpr std::array<Field, 28> kFields{{
    {"n_boids", nullptr, &Params::n_boids},
    {"n_nodes", nullptr, &Params::n_nodes},
    {"mass_ratio", &Params::mass_ratio},
    {"alpha_align", &Params::alpha_align},
    {"d_align", &Params::d_align},
    {"u_repel", &Params::u_repel},
    {"d_repel", &Params::d_repel},
    {"alpha_bend", &Params::alpha_bend},
    {"gamma_damp", &Params::gamma_damp},
    {"k_spring", &Params::k_spring},
    {"f_interact", &Params::f_interact},
    {"d_interact", &Params::d_interact},
    {"dt", &Params::dt},
    {"t_max", &Params::t_max},
    {"init_radius", &Params::init_radius},
    {"inner_radius", &Params::inner_radius},
    {"sample_every", nullptr, &Params::sample_every},
    {"gsd_every", nullptr, &Params::gsd_every},
    {"window", &Params::window},
    {"border_band", &Params::border_band},
    {"bullet_dispersion", &Params::bullet_dispersion},
    {"bullet_polarization", &Params::bullet_polarization},
    {"circulating_tangential", &Params::circulating_tangential},
    {"circulating_border", &Params::circulating_border},
    {"circle_max", &Params::circle_max},
    {"sprocket_min", &Params::sprocket_min},
    {"sprocket_dominance", &Params::sprocket_dominance},
    {"rotating_tangential", &Params::rotating_tangential},
}};

const Field* find_field(std::string_view name) {
  for (const auto& f : kFields)
    if (f.name == name) return &f;
  return nullptr;
}

// The shortest text that reads back as the same double.
std::string format_number(double v) {
  return shortest_text(v);
}

bool in_range(const KeySpec& s, double v) {
  if (std::isnan(v)) return false;
  const bool lo = s.min_inclusive ? v >= s.min : v > s.min;
  return lo && v <= s.max;
}

std::string range_error(const KeySpec& s, std::string_view shown) {
  return std::string(s.name) + " = " + std::string(shown) + ": must be " + describe_range(s);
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
  std::ostringstream os;
  if (s.type == KeyType::integer) {
    os << "an integer in [" << static_cast<long long>(s.min) << ", "
       << static_cast<long long>(s.max) << "]";
    return os.str();
  }
  os << (s.min_inclusive ? ">= " : "> ") << format_number(s.min);
  if (std::isfinite(s.max)) os << " and <= " << format_number(s.max);
  return os.str();
}

std::string_view to_string(Start s) {
  return s == Start::rotating ? "rotating" : "still";
}

std::string_view to_string(Integrator i) {
  return i == Integrator::semi_implicit ? "semi_implicit" : "explicit_euler";
}

std::string_view to_string(PairPrecision p) {
  return p == PairPrecision::double_precision ? "double" : "mixed";
}

double get_number(const Params& p, std::string_view name) {
  if (name == "seed") return static_cast<double>(p.seed);
  if (name == "start") return p.start == Start::rotating ? 0 : 1;
  if (name == "integrator") return p.integrator == Integrator::semi_implicit ? 0 : 1;
  if (name == "pair_precision") return p.pair_precision == PairPrecision::double_precision ? 0 : 1;
  const Field* f = find_field(name);
  if (f == nullptr) return std::nan("");
  return f->real ? p.*(f->real) : static_cast<double>(p.*(f->integer));
}

std::string get_text(const Params& p, std::string_view name) {
  if (name == "start") return std::string(to_string(p.start));
  if (name == "integrator") return std::string(to_string(p.integrator));
  if (name == "pair_precision") return std::string(to_string(p.pair_precision));
  if (name == "seed") return std::to_string(p.seed);
  const KeySpec* s = find_key(name);
  if (s != nullptr && s->type == KeyType::integer)
    return std::to_string(static_cast<long long>(get_number(p, name)));
  return format_number(get_number(p, name));
}

std::optional<std::string> set_number(Params& p, std::string_view name, double value) {
  const KeySpec* s = find_key(name);
  if (s == nullptr) return "unknown key '" + std::string(name) + "'";
  if (s->type == KeyType::choice)
    return std::string(name) + ": must be " + describe_range(*s) + ", not a number";
  if (!in_range(*s, value)) return range_error(*s, format_number(value));
  if (s->type == KeyType::integer && value != std::floor(value))
    return range_error(*s, format_number(value));
  if (name == "seed") {
    p.seed = static_cast<std::uint64_t>(value);
    return std::nullopt;
  }
  const Field* f = find_field(name);
  if (f->real)
    p.*(f->real) = value;
  else
    p.*(f->integer) = static_cast<int>(value);
  return std::nullopt;
}

std::optional<std::string> set_choice(Params& p, std::string_view name, std::string_view value) {
  const KeySpec* s = find_key(name);
  if (s == nullptr) return "unknown key '" + std::string(name) + "'";
  if (s->type != KeyType::choice)
    return std::string(name) + " = \"" + std::string(value) + "\": must be " + describe_range(*s);
  if (name == "start" && (value == "rotating" || value == "still")) {
    p.start = value == "rotating" ? Start::rotating : Start::still;
    return std::nullopt;
  }
  if (name == "integrator" && (value == "semi_implicit" || value == "explicit_euler")) {
    p.integrator =
        value == "semi_implicit" ? Integrator::semi_implicit : Integrator::explicit_euler;
    return std::nullopt;
  }
  if (name == "pair_precision" && (value == "double" || value == "mixed")) {
    p.pair_precision = value == "double" ? PairPrecision::double_precision : PairPrecision::mixed;
    return std::nullopt;
  }
  return std::string(name) + " = \"" + std::string(value) + "\": must be " + describe_range(*s);
}

std::optional<std::string> validate(const Params& p) {
  for (const auto& s : kSpecs) {
    if (s.type == KeyType::choice || s.name == "seed") continue;
    const double v = get_number(p, s.name);
    if (!in_range(s, v)) return range_error(s, get_text(p, s.name));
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
  p.alpha_bend = base.alpha_bend * s * s * s;
  p.gamma_damp = base.gamma_damp / s;
  p.k_spring = base.k_spring / (s * s);
  p.f_interact = base.f_interact * s;
  p.dt = base.dt * s;
  p.t_max = base.t_max * s;
  return p;
}

}  // namespace boidloop
