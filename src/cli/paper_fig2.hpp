#pragma once
// Fig. 2: the steady states over the grids of Table II's last three columns, (a) d_repel x
// d_align, (b) mass ratio x d_align, (c) N_boids x d_align: at every point the fraction of each
// flock label over its replicas and both starts, with the points that refinement added where
// the majority label changes along d_align, and the transition brackets.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"

namespace boidloop::cli {

/// The presets of the panels: fig2a, fig2b, fig2c.
std::vector<std::string> fig2_panels();

/// Runs the grids, writes DIR/fig2/fig2a.csv .. fig2c.csv and fig2a_transitions.csv ..
/// fig2c_transitions.csv, then draws DIR/fig2/fig2.png.
void make_fig2(const PaperContext& ctx);

}  // namespace boidloop::cli
