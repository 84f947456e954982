// The engine for the browser: core's Simulation and analysis' measures behind embind (Engine), and
// the parameters alone (Choice, which an Engine is too). Every value a control sets goes through
// core's Params (set_number, set_choice, set_text, validate), so a bad value gets the message the
// command line gives.

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/boundary_modes.hpp"
#include "analysis/classify.hpp"
#include "analysis/observables.hpp"
#include "core/checks.hpp"
#include "core/number_text.hpp"
#include "core/params.hpp"
#include "core/params_toml.hpp"
#include "core/simulation.hpp"
#include "io/config.hpp"
#include "io/loop_profile.hpp"

namespace boidloop::web {

using emscripten::val;

namespace {

constexpr int kModeMax = 40;

/// Whether the key waits for a reset: a running simulation cannot take it (the table says which).
bool applies_on_reset(const std::string& name) {
  const KeySpec* spec = find_key(name);
  return spec != nullptr && spec->needs_reset;
}

}  // namespace

/// The parameters of a page: those chosen and those the running run uses, and every check a
/// change needs (core's set_number, set_choice, set_text and validate, and the profiles evaluated
/// on the loop). A Choice alone runs nothing: the page's twin of the engine, which answers the
/// controls at once while the run steps elsewhere (web/page/sim.js). An Engine is a Choice with a
/// run, and takes each change the same way.
class Choice {
 public:
  Choice() = default;
  Choice(const Choice&) = delete;
  Choice& operator=(const Choice&) = delete;
  virtual ~Choice() = default;

  /// Starts again from the initial conditions of the chosen parameters and `seed`; an error
  /// message (and the old run kept) when they are invalid, else "".
  std::string reset(double seed) {
    Params p = params_;
    if (auto err = set_number(p, "seed", seed)) return *err;
    return start(p);
  }

  /// Starts again with `n_boids` boids at the density of the running run: core's
  /// similar_at_fixed_density (the benchmarks' rule, R grows as sqrt(N_boids)), applied to the
  /// chosen parameters with the running number of boids, so that every length shrinks, and every
  /// rate and mass changes, as the loop's size in units of the new R. An error message (and the
  /// old run kept) when the result is invalid, else "".
  std::string reset_at_fixed_density(int n_boids) {
    Params base = params_;
    base.n_boids = running_.n_boids;
    return start(similar_at_fixed_density(base, n_boids));  // start() checks every key's range
  }

  /// Sets a numeric key; the running run takes it at once unless it needs a reset.
  std::string set_param(const std::string& name, double value) {
    Params p = params_;
    if (auto err = set_number(p, name, value)) return *err;
    return adopt(p);
  }

  /// Sets a choice key from its spelling.
  std::string set_choice(const std::string& name, const std::string& value) {
    Params p = params_;
    if (auto err = boidloop::set_choice(p, name, value)) return *err;
    return adopt(p);
  }

  /// Sets a text key (a profile along the loop: an expression in s, or a list of factors).
  std::string set_text(const std::string& name, const std::string& value) {
    Params p = params_;
    if (auto err = boidloop::set_text(p, name, value)) return *err;
    return adopt(p);
  }

  /// Sets several keys at once from an object {key: number or choice text}, checked together (a
  /// config file or a preset); the first bad key's message, and nothing changed, or "". Keys that
  /// need a reset wait for one; the others reach the running run at once.
  std::string set_params(const val& values) {
    Params p = params_;
    const val names = val::global("Object").call<val>("keys", values);
    const int n = names["length"].as<int>();
    for (int i = 0; i < n; ++i) {
      const std::string name = names[i].as<std::string>();
      const val v = values[name];
      const KeySpec* spec = find_key(name);
      if (spec == nullptr) return "unknown key '" + name + "'";
      std::optional<std::string> err;
      if (spec->type == KeyType::choice) {
        if (!v.isString()) return name + ": must be one of " + std::string(spec->choices);
        err = boidloop::set_choice(p, name, v.as<std::string>());
      } else if (spec->type == KeyType::text) {
        if (!v.isString()) return name + ": must be " + describe_range(*spec);
        err = boidloop::set_text(p, name, v.as<std::string>());
      } else {
        if (!v.isNumber()) return name + ": must be a number";
        err = set_number(p, name, v.as<double>());
      }
      if (err) return *err;
    }
    return adopt(p);
  }

  double get_param(const std::string& name) const { return get_number(params_, name); }
  std::string get_text(const std::string& name) const { return boidloop::get_text(params_, name); }
  /// The value the running run uses (differs from get_param for keys awaiting a reset).
  double get_running(const std::string& name) const { return get_number(running_, name); }
  int n_boids() const { return running_.n_boids; }
  int n_nodes() const { return running_.n_nodes; }

  /// The chosen parameters as a config file `boidloop run` reads: the text it writes itself.
  std::string config_toml() const { return params_toml(params_); }

 protected:
  /// Starts the run of `p`, checked and evaluated on its loop: "" or why it cannot (the old run
  /// then stays). A Choice has no run to start.
  virtual std::string start_run(const Params& /*p*/, LoopProfile /*loop*/) { return ""; }
  /// Gives the running run `live` (the chosen parameters with the running sizes), checked.
  virtual void change_run(const Params& /*live*/, LoopProfile /*loop*/) {}

 private:
  // Starts the run of `p`, which becomes the chosen and the running parameters; its error
  // message, else "".
  std::string start(const Params& p) {
    LoopProfile loop;
    if (std::string err = checked(p, loop); !err.empty()) return err;
    if (std::string err = start_run(p, std::move(loop)); !err.empty()) return err;
    params_ = p;
    running_ = p;
    return "";
  }

  // Takes `p` as the chosen parameters, and into the running run all but the keys that wait for
  // a reset (sizes and initial conditions keep the running values there).
  std::string adopt(const Params& p) {
    if (auto err = validate(p)) return *err;
    Params live = p;
    for (const KeySpec& spec : key_specs())
      if (spec.needs_reset) spec.set(live, spec.get(running_));
    LoopProfile loop;
    if (std::string err = checked(live, loop); !err.empty()) return err;
    change_run(live, std::move(loop));
    params_ = p;
    running_ = live;
    return "";
  }

  // validate(p), then p's profiles evaluated on its loop into `loop`: "" or the first message.
  static std::string checked(const Params& p, LoopProfile& loop) {
    if (auto err = validate(p)) return *err;
    try {
      loop = io::loop_profile(p);
    } catch (const io::ConfigError& e) {
      return e.what();
    }
    return "";
  }

  Params params_;   // chosen
  Params running_;  // of the running run
};

/// core's Simulation with the parameters of a Choice, and analysis' measures of its state.
class Engine : public Choice {
 public:
  Engine() { reset(Params{}.seed); }

  /// Advances n steps, sampling the measures every sample_every steps; "" or why a step could not
  /// be taken: the message of the step that turned non-finite, or that the page's memory ran out
  /// (the run then stays stopped until a reset).
  std::string step(int n) {
    if (!failure_.empty()) return failure_;
    try {
      for (int k = 0; k < n; ++k) {
        sim_->step();
        t_ = t_base_ + static_cast<double>(sim_->state().step - step_base_) * sim_->params().dt;
        if (sim_->state().step % sim_->params().sample_every == 0) sample();
      }
    } catch (const NonFiniteError& e) {
      failure_ = e.what();
    } catch (const std::bad_alloc&) {
      // Most often the pairs of a dense system: each boid's neighbours within d_align.
      const Params& p = sim_->params();
      failure_ = "not enough memory in this page (at most 2 GiB) for a step of n_boids = " +
                 std::to_string(p.n_boids) + " with d_align = " + shortest_text(p.d_align) +
                 " in R = 1: fewer boids, a smaller d_align, or \"fixed density\" fit";
    }
    return failure_;
  }

  double time() const { return t_; }
  double steps() const { return static_cast<double>(sim_->state().step); }

  // Views into the state's arrays (valid until the next reset or memory growth).
  val boid_x() const { return view(sim_->state().x); }
  val boid_y() const { return view(sim_->state().y); }
  val boid_vx() const { return view(sim_->state().vx); }
  val boid_vy() const { return view(sim_->state().vy); }
  val node_x() const { return view(sim_->state().nx); }
  val node_y() const { return view(sim_->state().ny); }
  val node_ux() const { return view(sim_->state().ux); }
  val node_uy() const { return view(sim_->state().uy); }

  /// hash(State) as 16 hex digits (a JS number cannot hold 64 bits).
  std::string state_hash() const {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash(sim_->state())));
    return buf;
  }

  /// The observables of the current state, under the names (and in the order) of summary.json's
  /// "final" and "averages" (io/summary.cpp).
  val observables() const {
    ObserveOptions opt;
    opt.band = sim_->params().border_band;
    const Observables o = observe(sim_->state(), opt);
    val r = val::object();
    r.set("mean_speed", o.mean_speed);
    r.set("polarization", o.polarization);
    r.set("boid_tangential", o.boid_tangential);
    r.set("rotation", o.rotation);
    r.set("angular_momentum", o.angular_momentum);
    r.set("dispersion", o.dispersion);
    r.set("node_tangential", o.node_tangential);
    r.set("perimeter", o.perimeter);
    r.set("perimeter_over_2piR", o.perimeter_ratio);
    r.set("area", o.area);
    r.set("area_over_piR2", o.area_ratio);
    r.set("border_fraction", o.border_fraction);
    r.set("max_spring_strain", o.max_spring_strain);
    r.set("escaped", o.escaped);
    r.set("centroid_vx", o.centroid_vx);
    r.set("centroid_vy", o.centroid_vy);
    r.set("node_spin", o.node_spin);
    r.set("loop_crossed", o.loop_crossed);
    return r;
  }

  /// A_m / R for m = 0..kModeMax of the current loop (docs/model.md, "Boundary shape measures").
  val modes() const {
    const BoundaryModes m = boundary_modes(sim_->state(), kModeMax);
    return val::array(m.amplitude.begin(), m.amplitude.end());
  }

  /// The state label over the last `window` t_R of samples, with the numbers behind it.
  val classification() const {
    const std::vector<ClassifySample> all(samples_.begin(), samples_.end());
    const Params& run = sim_->params();
    const Classification c = classify(window_of(all, run.window), thresholds_from(run));
    val r = val::object();
    r.set("flock", c.flock);
    r.set("boundary", c.boundary);
    r.set("sprocket_m", c.sprocket_m);
    r.set("boundary_rotating", c.boundary_rotating);
    r.set("reason", c.reason);
    r.set("t_start", c.t_start);
    r.set("t_end", c.t_end);
    r.set("n_samples", c.n_samples);
    r.set("polarization", c.polarization);
    r.set("dispersion", c.dispersion);
    r.set("boid_tangential", c.boid_tangential);
    r.set("node_tangential", c.node_tangential);
    r.set("border_fraction", c.border_fraction);
    r.set("dominant_m", c.dominant_m);
    r.set("dominant_relative", c.dominant_relative);
    return r;
  }

  // A new run of `p`: core's Simulation, and the time and samples from 0.
  std::string start_run(const Params& p, LoopProfile loop) override {
    // A page has at most 2 GiB: sizes the model allows may not fit, and the old run then stays.
    std::unique_ptr<Simulation> sim;
    try {
      sim = std::make_unique<Simulation>(p, std::move(loop));
    } catch (const std::bad_alloc&) {
      return "n_boids = " + std::to_string(p.n_boids) + ", n_nodes = " + std::to_string(p.n_nodes) +
             ": not enough memory in this page (at most 2 GiB); the run is unchanged";
    }
    sim_ = std::move(sim);
    samples_.clear();
    t_ = t_base_ = 0;
    step_base_ = 0;
    failure_.clear();
    sample();
    return "";
  }

  void change_run(const Params& live, LoopProfile loop) override {
    // The time is counted from the last change of dt, so that it does not drift by sums.
    t_base_ = t_;
    step_base_ = sim_->state().step;
    sim_->set_params(live, std::move(loop));
  }

 private:
  static val view(const std::vector<double>& v) {
    return val(emscripten::typed_memory_view(v.size(), v.data()));
  }

  // One classifier sample; samples older than the window are dropped.
  void sample() {
    ObserveOptions opt;
    opt.band = sim_->params().border_band;
    samples_.push_back(make_sample(sim_->state(), t_, kModeMax, opt));
    while (!samples_.empty() && samples_.front().t < t_ - sim_->params().window - 1e-9)
      samples_.pop_front();
  }

  std::unique_ptr<Simulation> sim_;
  std::deque<ClassifySample> samples_;
  double t_ = 0;       // t / t_R
  double t_base_ = 0;  // the time at step step_base_, since when dt has not changed
  std::int64_t step_base_ = 0;
  std::string failure_;
};

/// Every config key with its symbol, meaning and allowed range.
val keys() {
  val out = val::array();
  int i = 0;
  for (const KeySpec& s : key_specs()) {
    val k = val::object();
    k.set("name", std::string(s.name));
    k.set("table", std::string(s.table));
    k.set("symbol", std::string(s.symbol));
    k.set("unit", std::string(s.unit));
    k.set("meaning", std::string(s.meaning));
    k.set("equation", std::string(s.equation));
    k.set("type", s.type == KeyType::integer ? "integer"
                  : s.type == KeyType::real  ? "real"
                  : s.type == KeyType::text  ? "text"
                                             : "choice");
    k.set("min", s.min);
    k.set("max", s.max);
    k.set("min_inclusive", s.min_inclusive);
    k.set("max_inclusive", s.max_inclusive);
    k.set("choices", std::string(s.choices));
    k.set("range", describe_range(s));
    k.set("default", get_number(Params{}, s.name));
    k.set("default_text", boidloop::get_text(Params{}, s.name));
    k.set("needs_reset", s.needs_reset);
    if (s.slider.lo != s.slider.hi) {
      val slider = val::object();
      slider.set("lo", s.slider.lo);
      slider.set("hi", s.slider.hi);
      slider.set("log", s.slider.log);
      k.set("slider", slider);
    }
    out.set(i++, k);
  }
  return out;
}

/// Whether this engine was compiled for WebAssembly SIMD (-msimd128; web/CMakeLists.txt).
bool simd() {
#ifdef __wasm_simd128__
  return true;
#else
  return false;
#endif
}

/// The message validate() gives for the key set to value on the defaults, or "" (for tests).
std::string check_value(const std::string& name, double value) {
  Params p;
  if (auto err = set_number(p, name, value)) return *err;
  return validate(p).value_or("");
}

}  // namespace boidloop::web

EMSCRIPTEN_BINDINGS(boidloop) {
  using namespace boidloop::web;
  emscripten::function("keys", &keys);
  emscripten::function("checkValue", &check_value);
  emscripten::function("appliesOnReset", &applies_on_reset);
  emscripten::function("simd", &simd);
  emscripten::class_<Choice>("Choice")
      .constructor<>()
      .function("reset", &Choice::reset)
      .function("resetAtFixedDensity", &Choice::reset_at_fixed_density)
      .function("setParam", &Choice::set_param)
      .function("setChoice", &Choice::set_choice)
      .function("setText", &Choice::set_text)
      .function("setParams", &Choice::set_params)
      .function("getParam", &Choice::get_param)
      .function("getText", &Choice::get_text)
      .function("getRunning", &Choice::get_running)
      .function("nBoids", &Choice::n_boids)
      .function("nNodes", &Choice::n_nodes)
      .function("configToml", &Choice::config_toml);
  emscripten::class_<Engine, emscripten::base<Choice>>("Engine")
      .constructor<>()
      .function("step", &Engine::step)
      .function("time", &Engine::time)
      .function("steps", &Engine::steps)
      .function("boidX", &Engine::boid_x)
      .function("boidY", &Engine::boid_y)
      .function("boidVx", &Engine::boid_vx)
      .function("boidVy", &Engine::boid_vy)
      .function("nodeX", &Engine::node_x)
      .function("nodeY", &Engine::node_y)
      .function("nodeUx", &Engine::node_ux)
      .function("nodeUy", &Engine::node_uy)
      .function("stateHash", &Engine::state_hash)
      .function("observables", &Engine::observables)
      .function("modes", &Engine::modes)
      .function("classification", &Engine::classification);
}
