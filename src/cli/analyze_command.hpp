#pragma once
// `boidloop analyze RUN_DIR`: the time averages, classification, modes and growth rates of a run,
// recomputed from its trajectory with another window or other thresholds.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace boidloop::cli {

struct AnalyzeOptions {
  std::string run_dir;
  std::vector<std::string> sets;  // [analysis] keys, e.g. window=20
  bool write = false;             // also write analysis.json into the run directory
};

CLI::App* add_analyze_command(CLI::App& app, AnalyzeOptions& o);

int analyze_command(const AnalyzeOptions& o);

}  // namespace boidloop::cli
