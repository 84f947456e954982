#include "cli/paper_fig1.hpp"

#include <filesystem>

#include "io/run_files.hpp"
#include "io/state_csv.hpp"
#include "render/montage.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

std::vector<std::string> fig1_series() {
  return {"fig1a", "fig1b", "fig1c", "fig1d", "fig1e"};
}

std::string fig1_row_title(const std::string& series) {
  if (series == "fig1a") return "(a) alpha_bend";
  if (series == "fig1b") return "(b) alpha_bend, d_repel = 0.35";
  if (series == "fig1c") return "(c) M_nodes/M_boids";
  if (series == "fig1d") return "(d) d_align, still start";
  if (series == "fig1e") return "(e) U_repel";
  return series;
}

int corrugation_index(const CurvatureMode& c) {
  return c.contrast >= 0.5 ? c.k : 0;
}

CsvTable fig1_table(const std::vector<std::pair<std::string, std::vector<PresetRun>>>& rows) {
  CsvTable t({"series", "i", "key", "value", "flock", "boundary", "sprocket_m", "rotating",
              "dominant_m", "dominant_relative", "k_curv", "c_curv", "corrugation_k", "band_3_7",
              "band_10_20", "dir"});
  for (const auto& [series, runs] : rows)
    for (const PresetRun& run : runs) {
      const RunRecord& r = run.record;
      const auto& [key, value] = run.varied.front();
      t.add({series, std::to_string(run.index), key, csv_number(value), r.flock, r.boundary,
             std::to_string(r.sprocket_m), r.rotating ? "1" : "0", std::to_string(r.dominant_m),
             csv_number(r.dominant_relative), std::to_string(r.curvature.k),
             csv_number(r.curvature.contrast), std::to_string(corrugation_index(r.curvature)),
             csv_number(r.band_3_7), csv_number(r.band_10_20), r.dir.string()});
    }
  return t;
}

namespace {

render::MontageRow montage_row(const std::string& series, const std::vector<PresetRun>& runs) {
  render::MontageRow row;
  row.title = fig1_row_title(series);
  for (const PresetRun& run : runs)
    row.panels.push_back({io::RunFiles(run.record.dir).read_final_state(),
                          render::format_value(run.varied.front().second)});
  return row;
}

}  // namespace

void make_fig1(const PaperContext& ctx) {
  std::vector<std::pair<std::string, std::vector<PresetRun>>> rows;
  for (const std::string& series : fig1_series())
    rows.emplace_back(series, run_preset(ctx, series));
  const fs::path dir = ctx.figure_dir("fig1");
  fs::create_directories(dir);
  fig1_table(rows).write(dir / "fig1.csv");
  std::vector<render::MontageRow> montage;
  for (const auto& [series, runs] : rows) montage.push_back(montage_row(series, runs));
  render::MontageStyle style;
  style.panel_size = ctx.quick ? 120 : 160;
  style.gap = 4;
  // Wide enough for the elongated loop of a bullet, which runs off the default 1.3 R.
  style.view_half_width = 1.6;
  render::write_montage_png(montage, style, (dir / "fig1.png").string());
}

}  // namespace boidloop::cli
