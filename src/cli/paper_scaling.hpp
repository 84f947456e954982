#pragma once
// The scalings of the transition lines, which the paper reads off Fig. 2 by eye: the d_align of
// the gas/circulating transition against N_boids (the paper: d_align ∝ N_boids^-1/2), and that
// of the circulating/bullet transition against the mass ratio (the paper: bullets are more likely
// with lighter boundaries). Each is located by refinement (configs/paper/scaling_n.toml,
// scaling_mass.toml) and fitted as a power law with its 95 % interval
// (analysis/power_law_fit.hpp).

#include <string>
#include <vector>

#include "analysis/power_law_fit.hpp"
#include "cli/paper_figure.hpp"
#include "cli/paper_points.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// One transition of a scaling: its row's value of the other key and the d_align bracket.
struct ScalingPoint {
  double value = 0;
  double lo = 0, hi = 0;
};

/// The first change of majority label along d_align, in each row, from `below` to anything
/// else (below non-empty), or from anything to `above` (below empty).
std::vector<ScalingPoint> scaling_points(const std::vector<sweep::Bracket>& brackets,
                                         const std::string& below, const std::string& above);

/// Columns kind, key, value, d_align_lo, d_align_hi, one row per point.
void add_scaling_rows(CsvTable& t, const std::string& kind, const std::string& key,
                      const std::vector<ScalingPoint>& points);

/// Columns kind, key, n, exponent, exponent_err, exponent_lo, exponent_hi, prefactor, chi2,
/// paper_exponent (nan where the paper gives none), contains_paper (1, 0, or "" without one),
/// reason.
void add_fit_row(CsvTable& t, const std::string& kind, const std::string& key,
                 const PowerLawFit& fit, double paper_exponent);

/// Runs the two presets, writes DIR/scaling/transitions.csv and fits.csv, and draws
/// DIR/scaling/scaling.png.
void make_scaling(const PaperContext& ctx);

}  // namespace boidloop::cli
