#pragma once
// `boidloop paper noise`: where rotational noise turns circulation and bullets into a gas. The
// state diagram over noise_rot = D_r t_R by d_align at Table I's 400 boids
// (configs/paper/noise.toml) and at a quarter of the density (noise_sparse.toml: 100 boids in
// the same loop), with replicas and refinement along d_align as in Fig. 2; then, row by row, the
// d_align where the gas ends and where the bullet begins, against D_r and against D_r over the
// density (the paper's Discussion: "phase diagrams ... scale with the ratio of density to noise
// strength"). docs/studies/noise.md reads them.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_points.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The presets of the study, the density of the first as the reference.
std::vector<std::string> noise_presets();

/// Rows of lines.csv for one preset's points, one per row of the diagram and kind of line:
/// preset, n_boids, density (n_boids / 400, Table I's density as 1), noise_rot,
/// noise_per_density (noise_rot / density), line (`gas_end`: the first change from gas along
/// d_align; `bullet_start`: the first change to bullet), d_align_lo, d_align_hi. A row without
/// such a change has none.
void add_noise_lines(CsvTable& t, const std::string& preset, int n_boids,
                     const std::vector<PresetPoint>& points);

/// Runs both presets, writes DIR/noise/noise.csv, noise_transitions.csv, noise_sparse.csv and
/// noise_sparse_transitions.csv (state_diagram.hpp's tables) and lines.csv, then draws noise.png
/// (scripts/paper/plot_noise.py).
void make_noise(const PaperContext& ctx);

}  // namespace boidloop::cli
