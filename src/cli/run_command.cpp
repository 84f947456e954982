#include "cli/run_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "cli/exit_status.hpp"
#include "cli/memory_limit.hpp"
#include "cli/progress.hpp"
#include "core/checks.hpp"
#include "core/errors.hpp"
#include "core/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/dir_lock.hpp"
#include "io/gsd.hpp"
#include "io/loop_profile.hpp"
#include "io/run_files.hpp"
#include "io/state_csv.hpp"
#include "io/suggest.hpp"
#include "sweep/run_dir.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one simulation and write config.toml, summary.json, timeseries.csv, trajectory.gsd, "
      "final_state.csv, checkpoint.bin and final.png into the output directory.");
  add_config_options(*cmd, o.config);
  cmd->add_option("--out", o.out,
                  "output directory, new or empty (default: runs/<date-time>); the run writes "
                  "beside it into OUT.staging-PID, renamed to OUT only when complete");
  cmd->add_flag("--overwrite", o.overwrite,
                "--out may name an existing run directory: it is replaced whole, and only once "
                "the new run is complete (a killed run leaves it as it was)");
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
  cmd->add_option("--no-warn", o.no_warn,
                  "do not warn about these constraints of the Appendix, e.g. --no-warn A10 (which "
                  "Table I itself breaks); the progress bar stays")
      ->delimiter(',')
      ->type_name("ID[,ID...]");
  cmd->add_flag("--allow-unstable", o.allow_unstable,
                "run even when dt breaks the integrator's stability limit");
  add_memory_limit_option(*cmd, o.memory_limit);
  cmd->footer(
      "Examples:\n"
      "  boidloop run                                  the default: Table I, rotating start, "
      "50 t_R\n"
      "  boidloop run configs/default.toml --set d_align=1.1 --set start=still --out runs/bullet\n"
      "  boidloop run --init runs/bullet/final_state.csv --set t_max=10\n"
      "  boidloop run --init runs/bullet/trajectory.gsd:50 --out runs/from-frame-50\n"
      "  boidloop run --restart runs/bullet/checkpoint.bin --t-max 100 --out runs/bullet-100\n"
      "  boidloop run --set d_align=1.2 --out runs/bullet --overwrite   replace that run\n"
      "One run at a time writes an --out: a second is refused with the first one's process id.\n"
      "--restart may write into the directory of its checkpoint, which it replaces whole.");
  return cmd;
}

namespace {

std::string default_out_dir() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "runs/%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

// The soft constraints --no-warn names; InputError for a name that is none of them.
std::vector<std::string> silenced(const Params& p, const RunOptions& o) {
  std::vector<std::string> soft;
  for (const auto& c : check(p, io::loop_profile(p)))
    if (c.severity == Severity::soft) soft.push_back(c.id);
  for (const std::string& id : o.no_warn) {
    if (std::find(soft.begin(), soft.end(), id) != soft.end()) continue;
    std::string list;
    for (const std::string& s : soft) list += (list.empty() ? "" : ", ") + s;
    const std::string near = io::closest_name(id, soft);
    throw io::ConfigError("--no-warn " + clip_text(id) + ": not a warning of the Appendix" +
                          (near.empty() ? "" : "; did you mean " + near + "?") +
                          " (the warnings are " + list + ")");
  }
  return o.no_warn;
}

// Refuses a dt that breaks a hard limit (unless allowed); prints the soft constraints it breaks
// that --no-warn does not name.
bool check_constraints(const Params& p, const RunOptions& o) {
  const std::vector<std::string> quiet = silenced(p, o);
  const LoopProfile loop = io::loop_profile(p);
  std::string hard, soft;
  for (const auto& c : check(p, loop)) {
    if (c.ok) continue;
    if (c.severity == Severity::soft && std::find(quiet.begin(), quiet.end(), c.id) != quiet.end())
      continue;
    std::ostringstream line;
    line << "  " << c.id << ": " << c.description << ": " << c.value << " should be "
         << (c.upper ? "<" : ">=") << " " << c.limit << "\n";
    (c.severity == Severity::hard ? hard : soft) += line.str();
  }
  if (!soft.empty() && !o.quiet)
    std::fprintf(stderr,
                 "boidloop: warning: outside the paper's constraints (Appendix; --no-warn ID "
                 "silences one):\n%s",
                 soft.c_str());
  if (hard.empty() || o.allow_unstable) return true;
  std::fprintf(stderr,
               "boidloop: error: dt = %g breaks the stability limit of %s:\n%s"
               "  use dt < %g, or --allow-unstable to run anyway\n",
               p.dt, std::string(to_string(p.integrator)).c_str(), hard.c_str(),
               max_stable_dt(p, loop));
  return false;
}

// A state CSV, or a GSD frame when the file (before an optional :FRAME) ends in .gsd.
State read_init(const std::string& spec) {
  const std::string path = io::split_frame_spec(spec).first;
  const bool gsd = path.size() >= 4 && path.compare(path.size() - 4, 4, ".gsd") == 0;
  State s = gsd ? io::read_gsd_state(spec) : io::read_state_file(spec);
  s.step = 0;  // a new run from this state
  return s;
}

struct Start {
  Params p;
  std::optional<State> state;
  std::vector<ClassifySample> history;  // a checkpoint's samples
};

// The parameters and start of the run: a checkpoint's, or the config's with an optional --init.
Start resolve_start(const RunOptions& o) {
  Params p;
  std::optional<State> start;
  std::vector<ClassifySample> history;
  if (!o.restart.empty()) {
    if (!o.config.config.empty() || !o.config.sets.empty() || o.config.seed)
      throw io::ConfigError("--restart " + o.restart +
                            ": the parameters come from the checkpoint; a config, --set or "
                            "--seed would break the continuation (use --t-max to run longer)");
    io::Checkpoint c = io::read_checkpoint(o.restart);
    p = c.params;
    start = std::move(c.state);
    history = std::move(c.samples);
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
  return {p, std::move(start), std::move(history)};
}

// The lock file lives beside --out, so its parent must exist before the lock is taken.
void make_parent(const fs::path& dir, const std::string& what) {
  const fs::path parent = dir.lexically_normal().parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw EnvironmentError(what + ": cannot create " + parent.string() + ": " + ec.message());
}

// True when --restart continues a run in its own directory, which it may then replace.
bool continues_in_place(const RunOptions& o, const fs::path& dir) {
  if (o.restart.empty()) return false;
  std::error_code ec;
  const fs::path from = fs::absolute(o.restart, ec).parent_path();
  return !ec && fs::equivalent(from, dir, ec);
}

}  // namespace

int run_command(const RunOptions& o) {
  auto [p, start, history] = resolve_start(o);
  if (!check_constraints(p, o)) return code(ExitStatus::bad_input);
  check_memory(p, 1, o.memory_limit);

  const fs::path dir = o.out.empty() ? default_out_dir() : o.out;
  const std::string what = "--out " + dir.string();
  make_parent(dir, what);
  const io::DirLock lock(io::RunFiles::lock_beside(dir), what, "run", true);

  sweep::RunDirOptions ro;
  ro.what = what;
  ro.existing =
      o.overwrite || continues_in_place(o, dir) ? io::Existing::replace : io::Existing::nothing;
  ro.threads = o.threads > 0 ? o.threads : max_threads();
  ro.init = o.restart.empty() ? o.init : o.restart;
  if (!o.restart.empty()) {
    // The checkpoint's own run directory holds the trajectory to continue.
    ro.history = std::move(history);
    ro.history_trajectory = io::RunFiles(fs::path(o.restart).parent_path()).trajectory().string();
  }
  const std::int64_t end = steps_for(p.t_max, p.dt);
  const std::int64_t first = start ? start->step : 0;
  ProgressBar bar(end - first, "steps", !o.quiet);
  ro.progress = [&bar](std::int64_t done) { bar.update(done); };
  const sweep::RunDirResult r = sweep::run_in_dir(dir, p, std::move(start), ro);
  bar.finish(r.last_step - r.first_step);

  if (r.info.status == io::RunStatus::failed) {
    std::fprintf(stderr,
                 "boidloop: error: the simulation became non-finite: %s\n"
                 "  the last finite sample (step %lld) is in %s\n",
                 r.info.message.c_str(), static_cast<long long>(r.last_step),
                 io::RunFiles(dir).final_state().string().c_str());
    return code(ExitStatus::simulation_failed);
  }
  if (!o.quiet)
    std::fprintf(stderr, "boidloop: %lld steps in %s (%.0f steps/s, %d threads) -> %s\n",
                 static_cast<long long>(r.info.steps), format_duration(r.info.wall_seconds).c_str(),
                 r.info.steps / std::max(r.info.wall_seconds, 1e-9), r.info.threads,
                 dir.string().c_str());
  return 0;
}

}  // namespace boidloop::cli
