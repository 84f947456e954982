#pragma once
// A state diagram over two keys, d_align the second: at every point the fraction of each flock
// label over its replicas and starts with its 95 % interval, and the changes of majority label
// along d_align as brackets. Fig. 2's panels and the noise study are drawn from these tables.

#include <string>
#include <vector>

#include "cli/paper_points.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// One row per point: panel, x_key, y_key, x (d_align), y (the other varied key, the first of
/// the sweep), refined, runs, frac_L, frac_L_lo, frac_L_hi for each flock label L, majority,
/// bistable, the means of polarization, dispersion, boid_tangential and border_fraction over
/// the point's runs, and its first run's dir.
CsvTable diagram_table(const std::string& panel, const std::vector<PresetPoint>& points);

/// One row per change of majority label along d_align: panel, y_key, y, below, above, x_lo,
/// x_hi (the neighbouring points' d_align), factor (x_hi / x_lo).
CsvTable diagram_transitions(const std::string& panel, const std::vector<PresetPoint>& points);

/// Throws std::invalid_argument unless every run varies two keys, d_align the second.
void check_diagram_shape(const std::string& panel, const std::vector<PresetRun>& runs);

}  // namespace boidloop::cli
