#pragma once
// The runs behind a figure: one preset sweep of configs/paper/ run into DIR/runs/<name>/ with
// resume on, so that finished runs are reused, then read back in the sweep's order (the grid's
// runs, then those its refinement added).

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_record.hpp"

namespace boidloop::cli {

struct PresetRun {
  int index = 0;    // the point's position in the sweep (first varied key slowest)
  int replica = 0;  // 0-based
  std::vector<std::pair<std::string, double>> varied;  // the varied keys and their values
  bool refined = false;  // a point that refinement added after the grid
  RunRecord record;
};

/// Runs (or reuses) every run of the preset `name` and reads each run's record. Throws
/// PaperError when a run failed, naming it.
std::vector<PresetRun> run_preset(const PaperContext& ctx, const std::string& name);

}  // namespace boidloop::cli
