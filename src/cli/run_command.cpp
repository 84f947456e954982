#include "cli/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "analysis/run_analysis.hpp"
#include "analysis/timeseries.hpp"
#include "cli/progress.hpp"
#include "core/checks.hpp"
#include "core/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/gsd.hpp"
#include "io/state_csv.hpp"
#include "io/summary.hpp"
#include "io/timeseries_csv.hpp"
#include "render/snapshot.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one simulation and write config.toml, summary.json, timeseries.csv, trajectory.gsd, "
      "final_state.csv, checkpoint.bin and final.png into the output directory.");
  add_config_options(*cmd, o.config);
  cmd->add_option("--out", o.out, "output directory (default: runs/<date-time>)");
  cmd->add_option("--init", o.init,
                  "start a new run from a state CSV (kind,x,y,vx,vy; e.g. a run's "
                  "final_state.csv) or a trajectory frame FILE.gsd[:FRAME] (default the last; "
                  "negative counts from the end); n_boids and n_nodes come from the file");
  cmd->add_option("--restart", o.restart,
                  "continue a run from its checkpoint.bin, bit for bit as if it had not stopped; "
                  "the parameters come from the checkpoint")
      ->excludes("--init");
  cmd->add_option("--t-max", o.t_max, "end time in t_R (default: the config's t_max)");
  cmd->add_option("--threads", o.threads,
                  "threads inside a step (default: all cores); the "
                  "results are the same bits for any count")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet,-q", o.quiet, "no progress bar and no warnings");
  cmd->add_flag("--allow-unstable", o.allow_unstable,
                "run even when dt breaks the integrator's stability limit");
  cmd->footer(
      "Examples:\n"
      "  boidloop run                                  the default: Table I, rotating start, "
      "50 t_R\n"
      "  boidloop run configs/default.toml --set d_align=1.1 --set start=still --out runs/bullet\n"
      "  boidloop run --init runs/bullet/final_state.csv --set t_max=10\n"
      "  boidloop run --init runs/bullet/trajectory.gsd:50 --out runs/from-frame-50\n"
      "  boidloop run --restart runs/bullet/checkpoint.bin --t-max 100 --out runs/bullet-100");
  return cmd;
}

namespace {

std::string default_out_dir() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "runs/%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

// Refuses a dt that breaks a hard limit (unless allowed); prints the soft constraints it breaks.
bool check_constraints(const Params& p, const RunOptions& o) {
  std::string hard, soft;
  for (const auto& c : check(p)) {
    if (c.ok) continue;
    std::ostringstream line;
    line << "  " << c.id << ": " << c.description << ": " << c.value << " should be "
         << (c.upper ? "<" : ">=") << " " << c.limit << "\n";
    (c.severity == Severity::hard ? hard : soft) += line.str();
  }
  if (!soft.empty() && !o.quiet)
    std::fprintf(stderr, "boidloop: warning: outside the paper's constraints (Appendix):\n%s",
                 soft.c_str());
  if (hard.empty() || o.allow_unstable) return true;
  std::fprintf(stderr,
               "boidloop: error: dt = %g breaks the stability limit of %s:\n%s"
               "  use dt < %g, or --allow-unstable to run anyway\n",
               p.dt, std::string(to_string(p.integrator)).c_str(), hard.c_str(), max_stable_dt(p));
  return false;
}

struct RunResult {
  io::RunInfo info;
  State last_good;  // the state written as final_state.csv and checkpoint.bin
};

io::GsdLog frame_log(const Observables& o) {
  return {{"mean_speed", o.mean_speed},
          {"polarization", o.polarization},
          {"boid_tangential", o.boid_tangential},
          {"node_tangential", o.node_tangential},
          {"perimeter", o.perimeter},
          {"area", o.area},
          {"escaped", static_cast<double>(o.escaped)}};
}

// Steps from the start state to round(t_max/dt); samples and frames fall on multiples of
// sample_every and gsd_every counted from step 0, so a restarted run records what the
// uninterrupted one would have.
RunResult simulate(Simulation& sim, TimeSeries& ts, io::GsdWriter* gsd, const RunOptions& o) {
  const Params& p = sim.params();
  const std::int64_t end = steps_for(p.t_max, p.dt);
  const std::int64_t first = sim.state().step;
  RunResult r;
  r.info.threads = sim.threads();
  ProgressBar bar(end - first, "steps", !o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  auto record = [&](bool last) {
    const State& s = sim.state();
    const bool sample = s.step % p.sample_every == 0 || last || s.step == first;
    const bool frame = gsd && (s.step % p.gsd_every == 0 || last || s.step == first);
    if (!sample && !frame) return;
    ts.record(s, p.dt);
    r.last_good = s;
    if (frame) gsd->write_frame(s, sim.time(), frame_log(ts.samples().back().obs));
    bar.update(s.step - first);
  };
  record(first == end);
  try {
    while (sim.state().step < end) {
      sim.step();
      record(sim.state().step == end);
    }
  } catch (const NonFiniteError& e) {
    r.info.status = "failed";
    r.info.message = e.what();
  }
  bar.finish(r.last_good.step - first);
  r.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.info.steps = sim.state().step - first;
  r.info.t = static_cast<double>(r.last_good.step) * p.dt;
  return r;
}

void write_outputs(const fs::path& dir, const Params& p, const RunResult& r, const TimeSeries& ts,
                   const Profile& profile) {
  io::write_file_atomic(dir / "config.toml", io::to_toml(p));
  io::write_file_atomic(dir / "timeseries.csv", io::timeseries_to_csv(ts));
  io::write_file_atomic(dir / "final_state.csv", io::state_to_csv(r.last_good));
  io::write_checkpoint((dir / "checkpoint.bin").string(), p, r.last_good);
  render::SnapshotStyle style;
  char label[64];
  std::snprintf(label, sizeof label, "t = %.1f t_R", r.info.t);
  style.label = label;
  render::write_png(r.last_good, style, (dir / "final.png").string());
  // The summary goes last: its presence marks a finished run directory.
  const ObserveOptions opt{p.border_band};
  const auto summary =
      io::summary_json(p, r.info, observe(r.last_good, opt), profile, analyze_run(p, ts.samples()));
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
}

// A state CSV, or a GSD frame when the file (before an optional :FRAME) ends in .gsd.
State read_init(const std::string& spec) {
  const std::string path = io::split_frame_spec(spec).first;
  const bool gsd = path.size() >= 4 && path.compare(path.size() - 4, 4, ".gsd") == 0;
  State s = gsd ? io::read_gsd_state(spec) : io::read_state_csv(spec);
  s.step = 0;  // a new run from this state
  return s;
}

// The parameters and start of the run: a checkpoint's, or the config's with an optional --init.
std::pair<Params, std::optional<State>> resolve_start(const RunOptions& o) {
  Params p;
  std::optional<State> start;
  if (!o.restart.empty()) {
    if (!o.config.config.empty() || !o.config.sets.empty() || o.config.seed)
      throw io::ConfigError("--restart " + o.restart +
                            ": the parameters come from the checkpoint; a config, --set or "
                            "--seed would break the continuation (use --t-max to run longer)");
    io::Checkpoint c = io::read_checkpoint(o.restart);
    p = c.params;
    start = std::move(c.state);
  } else {
    p = resolve_params(o.config);
    if (!o.init.empty()) {
      start = read_init(o.init);
      p.n_boids = start->n_boids();
      p.n_nodes = start->n_nodes();
    }
  }
  if (o.t_max) {
    if (auto err = set_number(p, "t_max", *o.t_max)) throw io::ConfigError("--t-max: " + *err);
  }
  if (auto err = validate(p))
    throw io::ConfigError((o.init.empty() ? o.restart : o.init) + ": " + *err);
  if (start && start->step > steps_for(p.t_max, p.dt))
    throw io::ConfigError("--restart " + o.restart +
                          ": the checkpoint is at t = " + std::to_string(start->step * p.dt) +
                          ", after t_max = " + std::to_string(p.t_max) + "; give a later --t-max");
  return {p, std::move(start)};
}

}  // namespace

int run_command(const RunOptions& o) {
  auto [p, start] = resolve_start(o);
  if (!check_constraints(p, o)) return 2;

  const fs::path dir = o.out.empty() ? default_out_dir() : o.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::fprintf(stderr, "boidloop: error: cannot create output directory '%s': %s\n",
                 dir.string().c_str(), ec ? ec.message().c_str() : "not a directory");
    return 2;
  }

  Simulation sim = start ? Simulation(p, std::move(*start)) : Simulation(p);
  sim.set_threads(o.threads > 0 ? o.threads : max_threads());
  TimeSeries ts(ObserveOptions{p.border_band});
  std::optional<io::GsdWriter> gsd;
  if (p.gsd_every > 0) gsd.emplace((dir / "trajectory.gsd").string());
  RunResult r = simulate(sim, ts, gsd ? &*gsd : nullptr, o);
  if (gsd) gsd->close();
  r.info.init = o.restart.empty() ? o.init : o.restart;
  write_outputs(dir, p, r, ts, sim.profile());

  if (r.info.status == "failed") {
    std::fprintf(stderr,
                 "boidloop: error: the simulation became non-finite: %s\n"
                 "  the last finite sample (step %lld) is in %s/final_state.csv\n",
                 r.info.message.c_str(), static_cast<long long>(r.last_good.step),
                 dir.string().c_str());
    return 1;
  }
  if (!o.quiet)
    std::fprintf(stderr, "boidloop: %lld steps in %s (%.0f steps/s, %d threads) -> %s\n",
                 static_cast<long long>(r.info.steps), format_duration(r.info.wall_seconds).c_str(),
                 r.info.steps / std::max(r.info.wall_seconds, 1e-9), sim.threads(),
                 dir.string().c_str());
  return 0;
}

}  // namespace boidloop::cli
