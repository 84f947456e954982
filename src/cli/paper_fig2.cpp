#include "cli/paper_fig2.hpp"

#include <filesystem>

#include "cli/paper_points.hpp"
#include "cli/paper_runs.hpp"
#include "cli/state_diagram.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

std::vector<std::string> fig2_panels() {
  return {"fig2a", "fig2b", "fig2c"};
}

void make_fig2(const PaperContext& ctx) {
  const fs::path dir = ctx.figure_dir("fig2");
  std::vector<std::pair<CsvTable, CsvTable>> tables;
  for (const std::string& panel : fig2_panels()) {
    const std::vector<PresetRun> runs = run_preset(ctx, panel);
    check_diagram_shape(panel, runs);
    const std::vector<PresetPoint> points = preset_points(runs);
    tables.emplace_back(diagram_table(panel, points), diagram_transitions(panel, points));
  }
  fs::create_directories(dir);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    tables[i].first.write(dir / (fig2_panels()[i] + ".csv"));
    tables[i].second.write(dir / (fig2_panels()[i] + "_transitions.csv"));
  }
  run_plot_script(ctx.tools, "plot_fig2.py", {dir.string()});
}

}  // namespace boidloop::cli
