#pragma once
// Running a sweep: every run in its own directory under the output directory, several at once,
// one results table, resumable after a kill at any moment, and shared across MPI ranks.

#include <functional>
#include <string>
#include <vector>

#include "sweep/points.hpp"
#include "sweep/spec.hpp"

namespace boidloop::sweep {

struct SweepOptions {
  std::string out;          // the output directory
  int jobs = 0;             // runs at once in this process; 0: the cores (shared between ranks)
  bool resume = false;      // continue in a non-empty `out`
  bool quiet = false;       // no messages about failed runs
  int threads_per_run = 1;  // threads inside each run's steps
  /// Called on rank 0 once with done = 0 before the first run, then after each finished run: runs
  /// finished in this sweep so far, and the runs it has to do (not done before a --resume).
  std::function<void(int done, int todo)> progress;
};

struct SweepReport {
  int total = 0;        // runs of the sweep
  int done_before = 0;  // already done when it started (--resume)
  int ran = 0;          // run now, over all ranks
  int failed = 0;       // rows of the final table with status "failed"
  int ranks = 1;        // processes that shared the runs (MPI ranks)
  double wall_s = 0;
  std::vector<RunPoint> runs;  // every run: the grid's, then those refinement added
};

/// Runs `spec` into o.out: out/<dir_name>/ per run (the files of `boidloop run`), results.csv and
/// results.jsonl with one row per run sorted by (point, replica), and sweep.json, the plan.
/// Throws io::ConfigError for bad input (a non-empty out without resume, a changed sweep).
SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& o);

}  // namespace boidloop::sweep
