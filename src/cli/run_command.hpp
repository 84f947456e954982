#pragma once
// `boidloop run`: one simulation, and the files it writes.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/config_options.hpp"

namespace boidloop::cli {

struct RunOptions {
  ConfigOptions config;
  std::string out;              // output directory; "" means runs/<timestamp>
  std::string init;             // a state CSV or trajectory frame (FILE.gsd[:FRAME]) to start from
  std::string restart;          // a checkpoint to continue
  std::optional<double> t_max;  // --t-max: the end time, overriding the config's t_max
  int threads = 0;              // 0: all cores
  bool quiet = false;
  bool allow_unstable = false;
  bool overwrite = false;    // replace the run directory at --out, once the new run is complete
  std::string memory_limit;  // --memory-limit SIZE; "" for the available memory
  std::vector<std::string> no_warn;  // soft constraints not to warn about (A10, ...)
};

/// Registers the subcommand; `o` must outlive parsing.
CLI::App* add_run_command(CLI::App& app, RunOptions& o);

/// Runs it; returns the exit code (0 done, 1 the simulation failed, 2 bad input).
int run_command(const RunOptions& o);

}  // namespace boidloop::cli
