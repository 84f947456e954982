#pragma once
// Fig. 3: the phase velocity omega/(k v0) of waves on the loop, Eq. (24), against lambda/R, for
// beta_swim = 0 (a) and 0.8 (b), at the five (mass ratio, alpha_bend) pairs of the paper's
// caption (those of Fig. 4). Pure theory: no runs.

#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// One line of Fig. 3 (and of Fig. 4): M_nodes/M_boids and alpha_bend/(M_boids v0^2 R).
struct Fig3Set {
  double mass_ratio;
  double alpha_bend;
};

/// The paper's five sets, in the order of its legend: mass ratio 3, 10, 25 at alpha_bend = 1e-3,
/// then alpha_bend = 1e-2 and 1e-4 at mass ratio 10.
std::vector<Fig3Set> fig3_sets();

/// The two panels' beta_swim: 0 and 0.8.
std::vector<double> fig3_betas();

/// Columns beta_swim, mass_ratio, alpha_bend, lambda_over_R, kR, phase_velocity: each set and
/// beta at n wavelengths spaced evenly in log lambda over [lambda_min, lambda_max] (in R).
CsvTable fig3_phase_velocity_table(int n = 200, double lambda_min = 0.01, double lambda_max = 3);

/// Columns beta_swim, mass_ratio, alpha_bend, k_crit_R, lambda_crit_over_R (Eq. 25, where the
/// phase velocity is v0) and lambda_075_over_R (where it is 0.75 v0).
CsvTable fig3_crossing_table();

/// Writes DIR/fig3/phase_velocity.csv and crossings.csv, then draws DIR/fig3/fig3.png.
void make_fig3(const PaperContext& ctx);

}  // namespace boidloop::cli
