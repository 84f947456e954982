#include "cli/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "analysis/timeseries.hpp"
#include "cli/progress.hpp"
#include "core/checks.hpp"
#include "core/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/state_csv.hpp"
#include "io/summary.hpp"
#include "io/timeseries_csv.hpp"
#include "render/snapshot.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one simulation and write config.toml, summary.json, timeseries.csv, final_state.csv "
      "and final.png into the output directory.");
  add_config_options(*cmd, o.config);
  cmd->add_option("--out", o.out, "output directory (default: runs/<date-time>)");
  cmd->add_option("--init", o.init,
                  "start from a state CSV (kind,x,y,vx,vy; e.g. a run's final_state.csv); "
                  "n_boids and n_nodes come from the file");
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
      "  boidloop run --init runs/bullet/final_state.csv --set t_max=10");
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
  State last_good;  // the state written as final_state.csv
};

RunResult simulate(Simulation& sim, TimeSeries& ts, const RunOptions& o) {
  const Params& p = sim.params();
  const std::int64_t total = steps_for(p.t_max, p.dt);
  RunResult r;
  r.info.threads = sim.threads();
  ProgressBar bar(total, "steps", !o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  ts.record(sim.state(), p.dt);
  r.last_good = sim.state();
  std::int64_t done = 0;
  try {
    for (; done < total; ++done) {
      sim.step();
      if ((done + 1) % p.sample_every == 0 || done + 1 == total) {
        ts.record(sim.state(), p.dt);
        r.last_good = sim.state();
        bar.update(done + 1);
      }
    }
    bar.finish(done);
  } catch (const NonFiniteError& e) {
    bar.finish(done);
    r.info.status = "failed";
    r.info.message = e.what();
  }
  r.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.info.steps = r.info.status == "failed" ? done : total;
  r.info.t = static_cast<double>(r.last_good.step) * p.dt;
  return r;
}

void write_outputs(const fs::path& dir, const Params& p, const RunResult& r, const TimeSeries& ts,
                   const Profile& profile) {
  io::write_file_atomic(dir / "config.toml", io::to_toml(p));
  io::write_file_atomic(dir / "timeseries.csv", io::timeseries_to_csv(ts));
  io::write_file_atomic(dir / "final_state.csv", io::state_to_csv(r.last_good));
  render::SnapshotStyle style;
  char label[64];
  std::snprintf(label, sizeof label, "t = %.1f t_R", r.info.t);
  style.label = label;
  render::write_png(r.last_good, style, (dir / "final.png").string());
  // The summary goes last: its presence marks a finished run directory.
  const auto summary = io::summary_json(p, r.info, observe(r.last_good), profile);
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace

int run_command(const RunOptions& o) {
  Params p = resolve_params(o.config);
  State start;
  if (!o.init.empty()) {
    start = io::read_state_csv(o.init);
    p.n_boids = start.n_boids();
    p.n_nodes = start.n_nodes();
    if (auto err = validate(p)) throw io::ConfigError(o.init + ": " + *err);
  }
  if (!check_constraints(p, o)) return 2;

  const fs::path dir = o.out.empty() ? default_out_dir() : o.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::fprintf(stderr, "boidloop: error: cannot create output directory '%s': %s\n",
                 dir.string().c_str(), ec ? ec.message().c_str() : "not a directory");
    return 2;
  }

  Simulation sim = o.init.empty() ? Simulation(p) : Simulation(p, start);
  sim.set_threads(o.threads > 0 ? o.threads : max_threads());
  TimeSeries ts;
  RunResult r = simulate(sim, ts, o);
  r.info.init = o.init;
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
