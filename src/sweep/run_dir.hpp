#pragma once
// One Params run into one directory: the simulation and the files of `boidloop run`. Both `run`
// and `sweep` go through here, so a sweep's run directory is exactly what `run` would write.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/classify.hpp"
#include "core/params.hpp"
#include "core/state.hpp"
#include "io/staged_dir.hpp"
#include "io/summary.hpp"

namespace boidloop::sweep {

struct RunDirOptions {
  io::Existing existing = io::Existing::nothing;  // what may stand at the directory already
  std::string what;  // how messages name the directory ("--out runs/a"; default its path)
  int threads = 1;   // threads inside a step
  std::string init;  // recorded in summary.json as the start ("" for Appendix A1)
  std::function<void(std::int64_t steps_done)> progress;  // called after each recorded step
  // A restart's past (its checkpoint's samples, and the trajectory beside it): with them the
  // run's timeseries.csv and trajectory.gsd are those of the run that did not stop.
  std::vector<ClassifySample> history;
  std::string history_trajectory;  // "" or a trajectory.gsd that ends at the start state
};

struct RunDirResult {
  io::RunInfo info;         // failed when the state became non-finite
  std::int64_t first_step;  // the step the run started from
  std::int64_t last_step;   // the step of the last finite sample (final_state.csv)
  nlohmann::json summary;   // what summary.json holds
};

/// Simulates `p` from `start` (or Appendix A1) to t_max and writes config.toml, timeseries.csv,
/// trajectory.gsd (when gsd_every > 0), final_state.csv, checkpoint.bin, final.png and, last,
/// summary.json into a staging directory beside `target`, which then takes the target's place
/// whole (io/staged_dir): the target holds the old files or all of the new ones, never a mix.
/// Throws InputError when the target may not be written (o.existing), EnvironmentError when a
/// file cannot be written; a non-finite state is not an exception but info.status == "failed".
RunDirResult run_in_dir(const std::filesystem::path& target, const Params& p,
                        std::optional<State> start, const RunDirOptions& o);

/// True when `dir` holds a summary.json: it is written last, so the run there finished.
bool run_dir_complete(const std::filesystem::path& dir);

}  // namespace boidloop::sweep
