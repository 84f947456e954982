#pragma once
// `boidloop sweep`: a series or grid of runs from a sweep file (docs/sweeps.md).

#include <CLI/CLI.hpp>
#include <string>

namespace boidloop::cli {

struct SweepCommandOptions {
  std::string spec;  // the sweep file
  std::string out;
  int jobs = 0;  // 0: all cores
  bool resume = false;
  bool quiet = false;
  int threads_per_run = 1;
  std::string memory_limit;  // --memory-limit SIZE; "" for the available memory
};

/// Registers the subcommand; `o` must outlive parsing.
CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions& o);

/// "3/6 runs  12.0s elapsed  15 runs/min  12.0s left": the progress of a sweep after `elapsed`
/// seconds, as one line without terminal codes.
std::string sweep_progress_line(int done, int todo, double elapsed);

/// Runs it; returns the exit code (0 every run completed, 1 some run failed, 2 bad input).
int sweep_command(const SweepCommandOptions& o);

}  // namespace boidloop::cli
