#include "cli/sweep_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cli/exit_status.hpp"
#include "cli/memory_limit.hpp"
#include "cli/progress.hpp"
#include "core/memory_estimate.hpp"
#include "io/config.hpp"
#include "io/run_files.hpp"
#include "sweep/comm.hpp"
#include "sweep/points.hpp"
#include "sweep/run_sweep.hpp"
#include "sweep/spec.hpp"

namespace boidloop::cli {

namespace {

// On a terminal one line redrawn in place; elsewhere (a batch job's log) a line at most every
// 30 s and after the last run.
class SweepProgress {
 public:
  explicit SweepProgress(bool enabled)
      : enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0), start_(Clock::now()) {}

  void update(int done, int todo) {
    if (!enabled_) return;
    const auto now = Clock::now();
    const bool last = done == todo;
    if (!last && done > 0 && now - shown_ < (terminal_ ? kTerminalEvery : kLogEvery)) return;
    shown_ = now;
    const std::string line =
        sweep_progress_line(done, todo, std::chrono::duration<double>(now - start_).count());
    if (terminal_)
      std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), last ? "\n" : "");
    else
      std::fprintf(stderr, "boidloop: %s\n", line.c_str());
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr auto kTerminalEvery = std::chrono::milliseconds(200);
  static constexpr auto kLogEvery = std::chrono::seconds(30);
  bool enabled_;
  bool terminal_;
  Clock::time_point start_;
  Clock::time_point shown_{};
};

}  // namespace

std::string sweep_progress_line(int done, int todo, double elapsed) {
  const double per_min = elapsed > 0 ? 60.0 * done / elapsed : 0;
  const double left = done > 0 ? elapsed * (todo - done) / done : NAN;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d/%d runs  %s elapsed  %.3g runs/min  %s left", done, todo,
                format_duration(elapsed).c_str(), per_min, format_duration(left).c_str());
  return buf;
}

CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a series or grid of simulations from a sweep file: each run in its own directory "
      "(the files of `boidloop run`, without trajectory.gsd unless the file asks), several at "
      "once, and one row per run in results.csv and results.jsonl (varied values, seed, "
      "classification, time averages, dominant mode, growth rates, wall time).");
  cmd->add_option("spec", o.spec, "the sweep file (TOML; docs/sweeps.md)")->required();
  cmd->add_option("--out", o.out, "output directory, empty or new (or the same with --resume)")
      ->required();
  cmd->add_option(
         "--jobs,-j", o.jobs,
         "runs at once in this process (default: one per core it may use; under mpirun the "
         "cores of a machine are shared among its ranks)")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("--resume", o.resume,
                "continue an interrupted sweep in --out: finished runs are kept, the staging "
                "directories of unfinished runs are removed and those runs run again");
  cmd->add_flag("--quiet,-q", o.quiet, "no progress bar and no messages about failed runs");
  cmd->add_option("--threads-per-run", o.threads_per_run,
                  "threads inside each run's steps (default 1; results are the same bits)")
      ->check(CLI::Range(1, 1024));
  add_memory_limit_option(*cmd, o.memory_limit);
  cmd->footer(
      "A sweep file (see docs/sweeps.md):\n"
      "  [sweep]\n"
      "  replicas = 2            # seeds per point, each derived from seed, point and replica\n"
      "  starts = [\"rotating\", \"still\"]   # every point from both starts (optional)\n"
      "  refine = { key = \"alpha_bend\", until_factor = 1.25 }   # bisect where the state\n"
      "                          # changes, after the grid (optional)\n"
      "  seed = 1\n"
      "  [base.run]\n"
      "  t_max = 20\n"
      "  [vary.alpha_bend]\n"
      "  first = 1e-4            # 1e-4 * 1.7^i, i = 0..10\n"
      "  factor = 1.7\n"
      "  count = 11\n"
      "  [vary.n_boids]\n"
      "  values = [100, 400]     # or log = { min, max, count } or linear = { ... }\n"
      "  [derived]\n"
      "  d_repel = \"0.1 * sqrt(n_boids / 400)\"\n"
      "\n"
      "Examples:\n"
      "  boidloop sweep fig1a.toml --out runs/fig1a\n"
      "  boidloop sweep fig1a.toml --out runs/fig1a --resume     after a kill or a reboot\n"
      "  mpirun -np 4 boidloop sweep fig1a.toml --out runs/fig1a  ranks share the runs\n"
      "\n"
      "A sweep killed at any moment loses no finished run with --resume: a run directory counts\n"
      "as done once its summary.json is written (last), rows are appended whole, and the tables\n"
      "are sorted by point and replica at the end, with each point's label fractions.\n"
      "\n"
      "Exit status: 0 every run completed, 1 some run failed (its row says why), 2 bad input.");
  return cmd;
}

namespace {

// The largest run of the sweep, as many times as runs go at once (--jobs, else one per core).
void check_sweep_memory(const sweep::SweepSpec& spec, const SweepCommandOptions& o) {
  const std::vector<sweep::RunPoint> runs = sweep::expand(spec);
  if (runs.empty()) return;
  const auto largest = std::max_element(runs.begin(), runs.end(), [](const auto& a, const auto& b) {
    return estimate_memory(a.params).total() < estimate_memory(b.params).total();
  });
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int at_once = std::min<int>(static_cast<int>(runs.size()), o.jobs > 0 ? o.jobs : cores);
  check_memory(largest->params, at_once, o.memory_limit);
}

}  // namespace

int sweep_command(const SweepCommandOptions& o) {
  const sweep::SweepSpec spec = sweep::read_sweep_spec(o.spec);
  check_sweep_memory(spec, o);
  sweep::SweepOptions so;
  so.out = o.out;
  so.jobs = o.jobs;
  so.resume = o.resume;
  so.quiet = o.quiet;
  so.threads_per_run = o.threads_per_run;
  SweepProgress progress(!o.quiet);
  so.progress = [&progress](int done, int todo) { progress.update(done, todo); };
  const sweep::SweepReport r = sweep::run_sweep(spec, so);
  const ExitStatus status = r.failed > 0 ? ExitStatus::simulation_failed : ExitStatus::success;
  if (sweep::Comm::world().rank() != 0) return code(status);
  if (!o.quiet)
    std::fprintf(
        stderr, "boidloop: sweep %s: %d runs (%d done before, %d now) in %s%s -> %s\n",
        spec.name.c_str(), r.total, r.done_before, r.ran, format_duration(r.wall_s).c_str(),
        r.ranks > 1 ? (" on " + std::to_string(r.ranks) + " ranks").c_str() : "", o.out.c_str());
  if (r.failed > 0) {
    std::fprintf(stderr,
                 "boidloop: error: %d of %d runs failed; see the status and message "
                 "columns of %s\n",
                 r.failed, r.total, io::SweepFiles(o.out).results_csv().string().c_str());
  }
  return code(status);
}

}  // namespace boidloop::cli
