#include "cli/paper_fig2.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace boidloop::cli {

namespace fs = std::filesystem;

std::vector<std::string> fig2_panels() {
  return {"fig2a", "fig2b", "fig2c"};
}

namespace {

double number_or_nan(const nlohmann::json& numbers, const char* key) {
  const auto it = numbers.find(key);
  return it != numbers.end() && it->is_number() ? it->get<double>() : std::nan("");
}

}  // namespace

CsvTable fig2_table(const std::string& panel, const std::vector<PresetRun>& runs) {
  CsvTable t({"panel", "x_key", "y_key", "x", "y", "flock", "boundary", "polarization",
              "dispersion", "boid_tangential", "border_fraction", "dir"});
  for (const PresetRun& run : runs) {
    if (run.varied.size() != 2 || run.varied[1].first != "d_align")
      throw std::invalid_argument(panel + ": a Fig. 2 preset varies two keys, d_align the second");
    const RunRecord& r = run.record;
    const auto& [y_key, y] = run.varied[0];
    t.add({panel, "d_align", y_key, csv_number(run.varied[1].second), csv_number(y), r.flock,
           r.boundary, csv_number(number_or_nan(r.numbers, "polarization")),
           csv_number(number_or_nan(r.numbers, "dispersion")),
           csv_number(number_or_nan(r.numbers, "boid_tangential")),
           csv_number(number_or_nan(r.numbers, "border_fraction")), r.dir.string()});
  }
  return t;
}

void make_fig2(const PaperContext& ctx) {
  const fs::path dir = ctx.figure_dir("fig2");
  std::vector<CsvTable> tables;
  for (const std::string& panel : fig2_panels())
    tables.push_back(fig2_table(panel, run_preset(ctx, panel)));
  fs::create_directories(dir);
  for (std::size_t i = 0; i < tables.size(); ++i)
    tables[i].write(dir / (fig2_panels()[i] + ".csv"));
  run_plot_script(ctx.tools, "plot_fig2.py", {dir.string()});
}

}  // namespace boidloop::cli
