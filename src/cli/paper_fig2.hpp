#pragma once
// Fig. 2: the steady states over the grids of Table II's last three columns, (a) d_repel x
// d_align, (b) mass ratio x d_align, (c) N_boids x d_align: at every point the fraction of each
// flock label over its replicas and both starts, with the points that refinement added where
// the majority label changes along d_align, and the transition brackets.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_points.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The presets of the panels: fig2a, fig2b, fig2c.
std::vector<std::string> fig2_panels();

/// One row per point: panel, x_key, y_key, x (d_align), y (the other varied key, the first of
/// the sweep), refined, runs, frac_L, frac_L_lo, frac_L_hi for each flock label L, majority,
/// bistable, the means of polarization, dispersion, boid_tangential and border_fraction over
/// the point's runs, and its first run's dir.
CsvTable fig2_table(const std::string& panel, const std::vector<PresetPoint>& points);

/// One row per change of majority label along d_align: panel, y_key, y, below, above, x_lo,
/// x_hi (the neighbouring points' d_align), factor (x_hi / x_lo).
CsvTable fig2_transitions(const std::string& panel, const std::vector<PresetPoint>& points);

/// Throws std::invalid_argument unless every run varies two keys, d_align the second.
void check_fig2_shape(const std::string& panel, const std::vector<PresetRun>& runs);

/// Runs the grids, writes DIR/fig2/fig2a.csv .. fig2c.csv and fig2a_transitions.csv ..
/// fig2c_transitions.csv, then draws DIR/fig2/fig2.png.
void make_fig2(const PaperContext& ctx);

}  // namespace boidloop::cli
