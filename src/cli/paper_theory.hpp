#pragma once
// `boidloop paper theory`: Sec. III C tested mode by mode on the five parameter sets of Fig. 4,
// several seeds each (configs/paper/theory.toml). Per run and mode m = 2..40: the growth rate, the
// phase velocity relative to the loop's rotation, the swim pressure's beta_m and delta_m, and the
// discrete loop's solver and Eq. (30) with the measured tension, beta_m and delta_m
// (analysis/mode_measurement.hpp); per run the measured tension against Eq. (A7).

#include <filesystem>

#include "analysis/mode_series.hpp"
#include "cli/paper_figure.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// The complex modes of a run directory's modes.csv (io::read_modes_csv).
ModeSeries read_mode_series(const std::filesystem::path& dir);

/// The corrections of the discrete loop to Eq. (22), m = 2..40, for `p` at the T of Eq. (A7)
/// (analysis/loop_stability.hpp): columns m, omega_eq22, continuum_over_eq22 (the ring's
/// curvature: 64 times the nodes, no damping), inextensible_factor (sqrt((m^2-1)^2 / (m^2
/// (m^2+1))), the inextensible ring without tension), nodes_over_continuum (the stencil's
/// discreteness), damped_over_undamped, growth (the damping's decay), phase_velocity (the loop's,
/// damped) and phase_velocity_eq24 (beta = 0).
CsvTable corrections_table(const Params& p);

/// Runs the preset, writes DIR/theory/per_mode.csv (one row per run and mode), tension.csv (one row
/// per run) and sets.csv (per parameter set, means and standard deviations over the seeds) and
/// corrections.csv (corrections_table of Table I), then
/// draws theory.png.
void make_theory(const PaperContext& ctx);

}  // namespace boidloop::cli
