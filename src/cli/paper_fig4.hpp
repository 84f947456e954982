#pragma once
// Fig. 4: ln(sum_{m=3..7} A_m/R) (a) and ln(sum_{m=10..20} A_m/R) (b) against t for the five runs
// of Fig. 3's parameter sets, with the growth rate fitted to each (analysis/growth_fit.hpp) and
// the delta_lag that Eq. (31) needs to give it.

#include <string>
#include <vector>

#include "cli/paper_figure.hpp"
#include "cli/paper_runs.hpp"
#include "cli/paper_table.hpp"

namespace boidloop::cli {

/// Columns run, mass_ratio, alpha_bend, t, ln_band_3_7, ln_band_10_20: every sample of every
/// run (a band sum of 0 gives -inf).
CsvTable fig4_band_table(const std::vector<PresetRun>& runs, const std::vector<BandSeries>& series);

/// Columns run, mass_ratio, alpha_bend, band, growth, gamma, gamma_err, t_start, t_end,
/// delta_lag (Eq. 31 solved for delta_lag; nan without growth), gamma_eq31_lag01 (Eq. 31 at
/// delta_lag = 0.1), reason: two rows per run, band "3_7" and "10_20".
CsvTable fig4_growth_table(const std::vector<PresetRun>& runs);

/// Runs the five runs, writes DIR/fig4/band_sums.csv and growth.csv, then draws fig4.png.
void make_fig4(const PaperContext& ctx);

}  // namespace boidloop::cli
