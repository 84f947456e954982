#pragma once
// `boidloop render`: a snapshot of one frame (PNG or SVG), a montage of several runs in the layout
// of the paper's Fig. 1, or a movie of a trajectory (through ffmpeg). This is the options and the
// choice among the three (render_snapshot, render_montage, render_movie); render_input reads what
// they draw, render_output holds what they share on the way out.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace boidloop::cli {

struct RenderOptions {
  std::vector<std::string> inputs;             // RUN_DIR, FILE.gsd[:FRAME] or state.csv
  std::optional<std::int64_t> frame;           // --frame; default the last
  std::string out;                             // --out for a snapshot
  std::optional<int> size;                     // pixels: image, montage panel or movie frame
  double view = 1.3;                           // half the visible width, in R
  bool springs = false;                        // draw the loop's springs
  std::optional<std::string> label;            // fixed label instead of the time
  bool no_label = false;                       // no label at all
  std::string montage;                         // --montage OUT
  std::vector<std::vector<std::string>> rows;  // --row TITLE INPUT...
  int columns = 0;                             // --columns: panels per row (0: all in one row)
  std::string value_key;                       // --value-key: the parameter each panel shows
  std::string title;                           // --title: the first row's title in the simple form
  bool sort = false;                           // --sort panels by the value of --value-key
  std::string movie;                           // --movie OUT
  double fps = 25.0;
  int every = 1;                  // every K-th trajectory frame
  std::string ffmpeg = "ffmpeg";  // the encoder
  bool quiet = false;
};

/// Registers the subcommand; `o` must outlive parsing.
CLI::App* add_render_command(CLI::App& app, RenderOptions& o);

/// Runs it; returns the exit code (0 done, 1 ffmpeg missing or failed, 2 bad input). Bad input
/// throws (main prints it and exits 2).
int render_command(const RenderOptions& o);

}  // namespace boidloop::cli
