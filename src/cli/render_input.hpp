#pragma once
// The INPUT of `boidloop render`: a run directory (its trajectory.gsd, else its final_state.csv), a
// trajectory FILE.gsd[:FRAME] or a state CSV, found on disk and read into the state to draw.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/state.hpp"

namespace boidloop::cli {

/// Where a picture comes from: a trajectory (with an optional frame from "FILE.gsd:K") or a state
/// CSV, and the run directory whose summary.json and config.toml describe it.
struct RenderInput {
  std::string arg;                         // as the user wrote it
  std::filesystem::path file;              // trajectory.gsd or the CSV
  bool gsd = false;                        // else CSV
  std::optional<std::int64_t> spec_frame;  // K of "FILE.gsd:K"
  std::filesystem::path run_dir;           // the directory, or the file's directory ("." for none)
};

/// What `arg` names. std::invalid_argument naming it when it is missing, a directory without
/// trajectory.gsd or final_state.csv, or a file that is neither .gsd nor .csv; FormatError for a
/// malformed ":K".
RenderInput find_render_input(const std::string& arg);

/// The run directory's summary.json as a JSON object, or nothing when it has none that parses;
/// InputError when the file is there but cannot be read (too large, unreadable).
std::optional<nlohmann::json> read_summary(const std::filesystem::path& run_dir);

/// One picture: the state, its time (NaN when unknown) and the frame it came from (-1 for a CSV).
struct Picture {
  State state;
  double time = NAN;
  std::int64_t frame = -1;
};

/// The state of `input` at `frame` (--frame; default the ":K" of the INPUT, else the last frame).
/// A CSV holds frame 0 (or -1) only; its time is the "t" of summary.json when the CSV is a run's
/// final_state.csv. std::invalid_argument for a frame given twice, a frame a CSV does not have or
/// an empty trajectory; FormatError for a frame out of range or a file that does not read.
Picture read_picture(const RenderInput& input, std::optional<std::int64_t> frame);

}  // namespace boidloop::cli
