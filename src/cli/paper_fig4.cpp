#include "cli/paper_fig4.hpp"

#include <cmath>
#include <filesystem>

#include "analysis/linear_theory.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

Params theory_params(const RunRecord& r) {
  Params p;
  p.mass_ratio = r.param("mass_ratio");
  p.alpha_bend = r.param("alpha_bend");
  return p;
}

// A free text cell: in double quotes, with any double quote in it dropped.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char ch : text)
    if (ch != '"') out += ch;
  return out + "\"";
}

void add_growth_row(CsvTable& t, const PresetRun& run, const char* band, const GrowthRecord& g) {
  const Params p = theory_params(run.record);
  const double lag = g.growth ? theory::delta_lag_from_growth(p, g.gamma) : std::nan("");
  t.add({std::to_string(run.index), csv_number(p.mass_ratio), csv_number(p.alpha_bend), band,
         g.growth ? "1" : "0", csv_number(g.gamma), csv_number(g.gamma_err), csv_number(g.t_start),
         csv_number(g.t_end), csv_number(lag), csv_number(theory::growth_rate_eq31(p, 0.1)),
         quoted(g.reason)});
}

}  // namespace

CsvTable fig4_band_table(const std::vector<PresetRun>& runs,
                         const std::vector<BandSeries>& series) {
  CsvTable t({"run", "mass_ratio", "alpha_bend", "t", "ln_band_3_7", "ln_band_10_20"});
  for (std::size_t i = 0; i < runs.size() && i < series.size(); ++i) {
    const std::string ratio = csv_number(runs[i].record.param("mass_ratio"));
    const std::string bend = csv_number(runs[i].record.param("alpha_bend"));
    const BandSeries& s = series[i];
    for (std::size_t k = 0; k < s.t.size(); ++k)
      t.add({std::to_string(runs[i].index), ratio, bend, csv_number(s.t[k]),
             csv_number(std::log(s.band_3_7[k])), csv_number(std::log(s.band_10_20[k]))});
  }
  return t;
}

CsvTable fig4_growth_table(const std::vector<PresetRun>& runs) {
  CsvTable t({"run", "mass_ratio", "alpha_bend", "band", "growth", "gamma", "gamma_err", "t_start",
              "t_end", "delta_lag", "gamma_eq31_lag01", "reason"});
  for (const PresetRun& run : runs) {
    add_growth_row(t, run, "3_7", run.record.growth_3_7);
    add_growth_row(t, run, "10_20", run.record.growth_10_20);
  }
  return t;
}

void make_fig4(const PaperContext& ctx) {
  const std::vector<PresetRun> runs = run_preset(ctx, "fig4");
  std::vector<BandSeries> series;
  for (const PresetRun& run : runs) series.push_back(read_band_series(run.record.dir));
  const fs::path dir = ctx.figure_dir("fig4");
  fs::create_directories(dir);
  fig4_band_table(runs, series).write(dir / "band_sums.csv");
  fig4_growth_table(runs).write(dir / "growth.csv");
  run_plot_script(ctx.tools, "plot_fig4.py", {dir.string()});
}

}  // namespace boidloop::cli
