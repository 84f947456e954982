#pragma once
// `boidloop paper soft_quarter`: a loop soft on one quarter (alpha_bend ten times lower on the
// nodes of s < 1/4, configs/paper/soft_quarter.toml) beside the uniform loop of the same seeds
// (soft_quarter_uniform.toml), Table I otherwise, rotating start. From every trajectory frame: the
// corrugation of each of 16 arcs along the loop (analysis/loop_corrugation.hpp) and the
// displacement of the node centroid from its start. docs/studies/soft_quarter.md reads them.

#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_table.hpp"
#include "core/state.hpp"

namespace boidloop::cli {

/// The arcs of the study and the running mean's half width (17 nodes of 150: wavelengths below
/// about 0.7 R count as corrugation, the m >= 10 of Fig. 4's upper band).
inline constexpr int kSoftQuarterArcs = 16;
inline constexpr int kSoftQuarterHalfWindow = 8;

/// One frame's row of halves.csv: loop, replica, t, the rms corrugation over the soft quarter's
/// arcs and over the others', and the centroid's distance from `start_cx`, `start_cy`.
std::vector<std::string> halves_row(const std::string& loop, int replica, double t,
                                    const std::vector<double>& arcs, const State& s,
                                    double start_cx, double start_cy);

/// Runs both presets, writes DIR/soft_quarter/kymograph.csv (loop, replica, t, arc, s_mid, rms),
/// halves.csv (halves_row of every frame) and runs.csv (per run: the late means of both halves
/// over t >= half the run, their ratio, the centroid's net displacement and the flock label),
/// then soft_quarter.png (scripts/paper/plot_soft_quarter.py).
void make_soft_quarter(const PaperContext& ctx);

}  // namespace boidloop::cli
