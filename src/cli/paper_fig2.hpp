#pragma once
// Fig. 2: the steady states (gas, circulating, bullet) over the grids of Table II's last three
// columns: (a) d_repel x d_align, (b) mass ratio x d_align, (c) N_boids x d_align.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The presets of the panels: fig2a, fig2b, fig2c.
std::vector<std::string> fig2_panels();

/// Columns panel, x_key, y_key, x, y, flock, boundary, polarization, dispersion,
/// boid_tangential, border_fraction, dir: one row per run, x the d_align of the run and y the
/// other varied key (the first of the sweep).
CsvTable fig2_table(const std::string& panel, const std::vector<PresetRun>& runs);

/// Runs the grids, writes DIR/fig2/fig2a.csv .. fig2c.csv, then draws DIR/fig2/fig2.png.
void make_fig2(const PaperContext& ctx);

}  // namespace boidloop::cli
