// boidloop.Simulation: a core Simulation and the samples its runs record. Stepping releases the
// GIL; between chunks of steps it takes the GIL back to check for Ctrl-C and call the progress
// callback, so a KeyboardInterrupt stops a run between two steps with a consistent state.

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/mode_series.hpp"
#include "analysis/timeseries.hpp"
#include "bindings.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/frame_log.hpp"
#include "io/gsd.hpp"
#include "io/loop_profile.hpp"

namespace boidloop::python {

namespace {

// Steps between two checks for signals: a few milliseconds at the default N.
constexpr std::int64_t kChunk = 64;
// The range of `boidloop run --threads`.
constexpr int kMaxThreads = 1024;

// Six significant digits, as `boidloop run` prints the constraints.
std::string shown(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The hard limits of core/model.hpp, as `boidloop run` checks them: a dt that makes the
// integrator unstable is a ValueError unless allowed. (Soft constraints: Params.constraints().)
const Params& stable(const Params& p, const LoopProfile& f, bool allow_unstable) {
  if (allow_unstable) return p;
  std::string broken;
  for (const Constraint& c : check(p, f)) {
    if (c.ok || c.severity != Severity::hard) continue;
    broken += "; " + c.id + ": " + c.description + ": " + shown(c.value) + " should be " +
              (c.upper ? "< " : ">= ") + shown(c.limit);
  }
  if (broken.empty()) return p;
  throw py::value_error("dt = " + shown(p.dt) + " breaks the stability limit of " +
                        std::string(to_string(p.integrator)) + broken + "; use dt < " +
                        shown(max_stable_dt(p, f)) + ", or allow_unstable=True to run anyway");
}

// The simulation of `p` with its loop's factors (io/loop_profile.hpp), from `start` or from the
// initial conditions.
Simulation make_simulation(const Params& p, std::optional<State> start, bool allow_unstable) {
  LoopProfile f = io::loop_profile(p);
  stable(p, f, allow_unstable);
  if (start) return Simulation(p, std::move(*start), std::move(f));
  return Simulation(p, std::move(f));
}

class PySimulation {
 public:
  PySimulation(const Params& p, std::optional<State> start, std::optional<int> threads,
               bool allow_unstable)
      : sim_(make_simulation(p, std::move(start), allow_unstable)),
        samples_(ObserveOptions{p.border_band}),
        allow_unstable_(allow_unstable) {
    set_threads(threads.value_or(max_threads()));
  }

  const Simulation& sim() const {
    check_idle();
    return sim_;
  }
  const State& state() const { return sim().state(); }
  std::span<const ClassifySample> samples() const {
    check_idle();
    return samples_.samples();
  }

  void set_threads(int n) {
    check_idle();
    check_not_in_callback("setting threads");
    if (n < 1 || n > kMaxThreads)
      throw py::value_error("threads = " + std::to_string(n) + ": must be in [1, " +
                            std::to_string(kMaxThreads) + "]");
    sim_.set_threads(n);
  }

  void set_params(const Params& p) {
    check_idle();
    check_not_in_callback("setting params");
    LoopProfile f = io::loop_profile(p);
    sim_.set_params(stable(p, f, allow_unstable_), std::move(f));
    samples_ = TimeSeries(ObserveOptions{p.border_band});
  }

  void clear_samples() {
    check_idle();
    check_not_in_callback("clear_samples()");
    samples_ = TimeSeries(ObserveOptions{sim_.params().border_band});
  }

  void step(std::int64_t n) {
    check_idle();
    check_not_in_callback("step()");
    if (n < 0) throw py::value_error("n = " + std::to_string(n) + ": must be >= 0");
    const std::int64_t end = sim_.state().step + n;
    while (sim_.state().step < end) {
      advance(std::min(kChunk, end - sim_.state().step), false);
      check_signals();
    }
  }

  // To step round(t/dt) (or `steps` more) as `boidloop run` does, recording a sample at the
  // start, every sample_every steps counted from step 0, at every trajectory frame and at the end;
  // frames go where `boidloop run` writes them (every gsd_every steps from step 0, the first and
  // the last), so that the same Params and seed give the same bytes.
  void run(const py::object& self, std::optional<double> t, std::optional<std::int64_t> steps,
           const std::optional<std::filesystem::path>& trajectory,
           std::optional<std::int64_t> every, const std::optional<py::function>& callback,
           const std::optional<py::function>& progress,
           std::optional<std::int64_t> progress_every) {
    check_idle();
    check_not_in_callback("run()");
    const Params& p = sim_.params();
    const std::int64_t first = sim_.state().step;
    const std::int64_t end = end_step(t, steps);
    const std::int64_t total = end - first;
    const std::int64_t report =
        positive("progress_every", progress_every, std::max<std::int64_t>(1, total / 100));
    const std::int64_t call = positive("every", every, p.sample_every);
    if (trajectory && p.gsd_every == 0)
      throw py::value_error("trajectory: gsd_every = 0 writes no frames; set gsd_every > 0");
    Frames frames(trajectory, sim_.model());
    // A run that goes on from the last one's end has its first sample already.
    const bool sampled = !samples_.empty() && samples_.samples().back().step == first;
    if (!sampled || frames.writer) record(!sampled, frames.writer ? &*frames.writer : nullptr);
    std::int64_t next_report = first + report;
    while (sim_.state().step < end) {
      const std::int64_t s = sim_.state().step;
      const std::int64_t next_sample = next_multiple(s, p.sample_every);
      const std::int64_t next_frame = frames.writer ? next_multiple(s, p.gsd_every) : end;
      const std::int64_t next_call = callback ? next_multiple(s, call) : end;
      const std::int64_t stop =
          std::min({end, next_sample, next_frame, next_call, next_report, s + kChunk});
      const bool frame = frames.writer && (stop == next_frame || stop == end);
      advance(stop - s, stop == next_sample || stop == end || frame,
              frame ? &*frames.writer : nullptr);
      if (callback && (stop == next_call || stop == end)) call_back(*callback, self);
      if (progress && (stop == next_report || stop == end)) (*progress)(stop - first, total);
      if (stop == next_report) next_report += report;
      check_signals();
    }
    frames.commit();
  }

 private:
  // Sets a flag for its lifetime: busy_ while the GIL is released for stepping, in_callback_
  // while run()'s callback runs. Only code holding the GIL reads or writes them, so another
  // Python thread that reaches this simulation while it steps sees busy_ and is refused, instead
  // of racing with the step.
  class Busy {
   public:
    explicit Busy(bool& flag) : flag_(flag) { flag_ = true; }
    ~Busy() { flag_ = false; }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

   private:
    bool& flag_;
  };

  void check_idle() const {
    if (busy_)
      throw std::runtime_error(
          "this Simulation is stepping in another thread: wait for its step() or run() to "
          "return");
  }

  // A trajectory written to a temporary name beside `path` and renamed onto it when the run
  // ends, also when an exception stops it: the file then holds the frames written so far.
  struct Frames {
    Frames(const std::optional<std::filesystem::path>& path, const Model& model) {
      if (!path) return;
      path_ = *path;
      tmp_ = io::temporary_name(path_);
      writer.emplace(tmp_.string(), false, io::gsd_writer_options(model));
    }
    ~Frames() {
      if (!writer) return;
      try {
        commit();
      } catch (const std::exception&) {
        std::error_code ec;
        std::filesystem::remove(tmp_, ec);  // the run's own exception is the one to report
      }
    }
    Frames(const Frames&) = delete;
    Frames& operator=(const Frames&) = delete;

    void commit() {
      if (!writer) return;
      writer->close();
      writer.reset();
      io::commit_file(tmp_, path_);
    }

    std::optional<io::GsdWriter> writer;

   private:
    std::filesystem::path path_, tmp_;
  };

  // The step run() ends at: round(t/dt) as `boidloop run` ends at round(t_max/dt), or `steps`
  // more than now.
  std::int64_t end_step(std::optional<double> t, std::optional<std::int64_t> steps) const {
    const std::int64_t now = sim_.state().step;
    if (steps) {
      if (t) throw py::value_error("run(): give t or steps, not both");
      if (*steps < 0) throw py::value_error("steps = " + std::to_string(*steps) + ": must be >= 0");
      return now + *steps;
    }
    Params with_t = sim_.params();
    if (t) {
      if (auto err = set_number(with_t, "t_max", *t)) throw py::value_error("t: " + *err);
    }
    const std::int64_t end = steps_for(with_t.t_max, with_t.dt);
    if (now > end)
      throw py::value_error("t = " + shown(with_t.t_max) +
                            ": the simulation is already at t = " + shown(sim_.time()));
    return end;
  }

  static std::int64_t positive(const char* name, std::optional<std::int64_t> given,
                               std::int64_t fallback) {
    const std::int64_t v = given.value_or(fallback);
    if (v < 1)
      throw py::value_error(std::string(name) + " = " + std::to_string(v) + ": must be >= 1");
    return v;
  }

  static std::int64_t next_multiple(std::int64_t s, std::int64_t k) { return (s / k + 1) * k; }

  // The callback sees the simulation between two steps; stepping it or changing its params from
  // there would move the run's end and grid under its feet, so those raise meanwhile.
  void call_back(const py::function& f, const py::object& self) {
    Busy guard(in_callback_);
    f(self);
  }

  void check_not_in_callback(const char* what) const {
    if (in_callback_)
      throw std::runtime_error(std::string(what) +
                               " from run()'s callback: the callback may read the simulation, "
                               "not step it or change it");
  }

  void advance(std::int64_t n, bool sample_after, io::GsdWriter* frame = nullptr) {
    Busy busy(busy_);
    py::gil_scoped_release free;
    sim_.advance(n);
    if (sample_after) samples_.record(sim_.state(), sim_.params().dt);
    if (frame) write_frame(*frame);
  }

  void record(bool sample, io::GsdWriter* frame) {
    Busy busy(busy_);
    py::gil_scoped_release free;
    if (sample) samples_.record(sim_.state(), sim_.params().dt);
    if (frame) write_frame(*frame);
  }

  // The frame of the last sample recorded (that of the current state), logged as `boidloop run`
  // logs it.
  void write_frame(io::GsdWriter& w) {
    ModeSeries modes;
    modes.record(sim_.state(), sim_.params().dt);
    w.write_frame(sim_.state(), sim_.time(),
                  io::frame_log(samples_.samples().back(), modes.samples().back(), w));
  }

  static void check_signals() {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

  Simulation sim_;
  TimeSeries samples_;
  bool allow_unstable_;
  bool busy_ = false;
  bool in_callback_ = false;
};

// Any Python value, so that a seed of the wrong type gets the message of the seed key.
Params with_seed(Params p, const py::object& seed) {
  if (!seed.is_none()) {
    set_key(p, "seed", seed);
    if (auto err = validate(p)) throw py::value_error(*err);
  }
  return p;
}

PySimulation from_gsd(const std::string& path, std::int64_t frame, std::optional<Params> params,
                      std::optional<int> threads, bool allow_unstable) {
  State s = io::GsdReader(path).read_frame(frame).state;
  Params p = params.value_or(Params{});
  p.n_boids = s.n_boids();
  p.n_nodes = s.n_nodes();
  if (auto err = validate(p)) throw py::value_error(path + ": " + *err);
  return PySimulation(p, std::move(s), threads, allow_unstable);
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation> cls(
      m, "Simulation",
      "The model of the paper: boids inside a loop of nodes joined by springs.\n\n"
      "Simulation(params=Params(), seed=None, threads=None, state=None) starts from the initial "
      "conditions of Appendix A1 (seed replaces params.seed, as `boidloop run --seed`), or from "
      "`state` (a boidloop.State whose sizes set n_boids and n_nodes must match). threads: "
      "threads inside a step, 1 to 1024 (default: OpenMP's default); the bits are the same for "
      "any count. A dt beyond the integrator's stability limit is a ValueError, as in "
      "`boidloop run`, unless allow_unstable=True (every loading function takes it too).\n\n"
      "The same Params and seed give the same bits as `boidloop run` after the same steps. Array "
      "properties return copies. step() and run() release the GIL and stop cleanly on Ctrl-C; "
      "another thread that uses the simulation meanwhile gets a RuntimeError.");
  refuse_pickle(cls,
                "save_checkpoint() writes its params and state, and "
                "Simulation.from_checkpoint() continues it bit for bit");
  cls.def(py::init([](std::optional<Params> params, const py::object& seed,
                      std::optional<int> threads, std::optional<State> state, bool allow_unstable) {
            return PySimulation(with_seed(params.value_or(Params{}), seed), std::move(state),
                                threads, allow_unstable);
          }),
          py::arg("params") = py::none(), py::arg("seed") = py::none(),
          py::arg("threads") = py::none(), py::arg("state") = py::none(),
          py::arg("allow_unstable") = false);
  cls.def_static(
      "from_config",
      [](const std::string& path, const py::object& seed, std::optional<int> threads,
         bool allow_unstable) {
        return PySimulation(with_seed(io::load_config(path), seed), std::nullopt, threads,
                            allow_unstable);
      },
      py::arg("path"), py::arg("seed") = py::none(), py::arg("threads") = py::none(),
      py::arg("allow_unstable") = false,
      "A new simulation from a TOML config file (as `boidloop run CONFIG --seed N`).");
  cls.def_static(
      "from_checkpoint",
      [](const std::string& path, std::optional<int> threads, bool allow_unstable) {
        io::Checkpoint c = io::read_checkpoint(path);
        return PySimulation(c.params, std::move(c.state), threads, allow_unstable);
      },
      py::arg("path"), py::arg("threads") = py::none(), py::arg("allow_unstable") = false,
      "The simulation a checkpoint.bin holds, parameters and step included: running it on "
      "continues the run bit for bit (as `boidloop run --restart`).");
  cls.def_static("from_gsd", &from_gsd, py::arg("path"), py::arg("frame") = -1,
                 py::arg("params") = py::none(), py::arg("threads") = py::none(),
                 py::arg("allow_unstable") = false,
                 "The state of a trajectory frame (negative counts from the end), step included, "
                 "with `params` (default Params()) whose n_boids and n_nodes come from the file. "
                 "A boidloop trajectory holds exact doubles, so with the run's params this "
                 "continues it bit for bit.");
  cls.def("step", &PySimulation::step, py::arg("n") = 1,
          "Takes n steps (no samples are recorded).");
  cls.def(
      "run",
      [](const py::object& self, std::optional<double> t, std::optional<std::int64_t> steps,
         const std::optional<std::filesystem::path>& trajectory, std::optional<std::int64_t> every,
         const std::optional<py::function>& callback, const std::optional<py::function>& progress,
         std::optional<std::int64_t> progress_every) {
        self.cast<PySimulation&>().run(self, t, steps, trajectory, every, callback, progress,
                                       progress_every);
      },
      py::arg("t") = py::none(), py::kw_only(), py::arg("steps") = py::none(),
      py::arg("trajectory") = py::none(), py::arg("every") = py::none(),
      py::arg("callback") = py::none(), py::arg("progress") = py::none(),
      py::arg("progress_every") = py::none(),
      "Steps until time t (in t_R; default params.t_max), i.e. to step round(t/dt), or `steps` "
      "more steps, recording a sample (observables and Fourier modes) at the start, every "
      "sample_every steps and at the end, as `boidloop run` does for timeseries.csv.\n\n"
      "trajectory: a path; the run writes a GSD trajectory there, the frames `boidloop run` "
      "writes (the first, every params.gsd_every steps counted from step 0, the last) with the "
      "same logs, so that a fresh Simulation(params, seed) run to params.t_max gives the bytes "
      "of that run's trajectory.gsd. Each frame also records a sample. The file is written "
      "under a temporary name and renamed when the run ends (also when an exception stops it, "
      "with the frames so far).\n"
      "callback(sim): called with this simulation after every `every` steps (the steps that are "
      "multiples of every, counted from step 0; default params.sample_every) and after the "
      "last; it may read the simulation, not step it.\n"
      "progress(done, total): called every progress_every steps (default: 1% of the run) and at "
      "the end.\n\n"
      "An exception raised by a callback, or Ctrl-C, stops the run between two steps with a "
      "consistent state. NonFiniteError when the state becomes non-finite: the state is then "
      "that of the failed step.");
  cls.def(
      "save_checkpoint",
      [](const PySimulation& s, const std::string& path) {
        io::write_checkpoint(path, s.sim().params(), s.state());
      },
      py::arg("path"),
      "Writes params and state to a checkpoint (through a temporary file and a rename).");
  cls.def(
      "state_hash", [](const PySimulation& s) { return hash(s.state()); },
      "FNV-1a 64 of every bit of the state, step included (as the golden-hash tests)");
  cls.def_property(
      "params", [](const PySimulation& s) { return s.sim().params(); }, &PySimulation::set_params,
      "A copy of the parameters. Assigning new ones (same n_boids and n_nodes) goes on from "
      "the current state and starts a new series of samples.");
  cls.def_property(
      "threads", [](const PySimulation& s) { return s.sim().threads(); },
      &PySimulation::set_threads);
  cls.def_property_readonly(
      "state", [](const PySimulation& s) { return s.state(); }, "A copy of the state.");
  cls.def_property_readonly(
      "boid_positions",
      [](const PySimulation& s) { return pairs_to_array(s.state().x, s.state().y); },
      "(n_boids, 2) float64 copy: x, y / R");
  cls.def_property_readonly(
      "boid_velocities",
      [](const PySimulation& s) { return pairs_to_array(s.state().vx, s.state().vy); },
      "(n_boids, 2) float64 copy: v / v0");
  cls.def_property_readonly(
      "node_positions",
      [](const PySimulation& s) { return pairs_to_array(s.state().nx, s.state().ny); },
      "(n_nodes, 2) float64 copy, in loop order");
  cls.def_property_readonly(
      "node_velocities",
      [](const PySimulation& s) { return pairs_to_array(s.state().ux, s.state().uy); },
      "(n_nodes, 2) float64 copy");
  cls.def_property_readonly("n_boids", [](const PySimulation& s) { return s.state().n_boids(); });
  cls.def_property_readonly("n_nodes", [](const PySimulation& s) { return s.state().n_nodes(); });
  cls.def_property_readonly(
      "step_count", [](const PySimulation& s) { return s.state().step; }, "steps taken");
  cls.def_property_readonly(
      "time", [](const PySimulation& s) { return s.sim().time(); }, "step_count * dt, in t_R");
  cls.def_property_readonly(
      "samples",
      [](const PySimulation& s) {
        return std::vector<ClassifySample>(s.samples().begin(), s.samples().end());
      },
      "The samples run() recorded, as a list of Sample (copies).");
  cls.def(
      "timeseries", [](const PySimulation& s) { return samples_to_dict(s.samples()); },
      "The samples run() recorded as numpy arrays: 't', 'step', one array per observable, and "
      "'amplitude' and 'phase' of shape (n_samples, m_max + 1): A_m / R and phi_m.");
  cls.def("clear_samples", &PySimulation::clear_samples, "Forgets the recorded samples.");
  cls.def("__repr__", [](const PySimulation& s) {
    return "Simulation(n_boids=" + std::to_string(s.state().n_boids()) +
           ", n_nodes=" + std::to_string(s.state().n_nodes()) +
           ", step=" + std::to_string(s.state().step) + ", t=" + std::to_string(s.sim().time()) +
           ")";
  });
}

}  // namespace boidloop::python
