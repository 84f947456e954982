#pragma once
// Fig. 1: the five series of Table II (rows (a)-(e), 11 runs each; fewer with --quick), the
// final frame of every run in a montage with the row's varied parameter as its title and each
// panel's value in its corner.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The presets of the rows, top to bottom: fig1a .. fig1e.
std::vector<std::string> fig1_series();

/// A row's title: its letter, the varied parameter and what differs from Table I, e.g.
/// "(b) alpha_bend, d_repel = 0.35".
std::string fig1_row_title(const std::string& series);

/// The corrugation index of a final loop: the dominant turning-angle index k, or 0 when the loop
/// is smooth (contrast below 0.5, where k is noise; docs/classification.md).
int corrugation_index(const CurvatureMode& c);

/// Columns series, i, key, value, flock, boundary, sprocket_m, rotating, dominant_m,
/// dominant_relative, k_curv, c_curv, corrugation_k, band_3_7, band_10_20, dir.
CsvTable fig1_table(const std::vector<std::pair<std::string, std::vector<PresetRun>>>& rows);

/// Runs the series, writes DIR/fig1/fig1.csv, then the montage DIR/fig1/fig1.png.
void make_fig1(const PaperContext& ctx);

}  // namespace boidloop::cli
