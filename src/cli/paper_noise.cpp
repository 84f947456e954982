#include "cli/paper_noise.hpp"

#include <filesystem>

#include "cli/paper_runs.hpp"
#include "cli/paper_scaling.hpp"
#include "cli/state_diagram.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

std::vector<std::string> noise_presets() {
  return {"noise", "noise_sparse"};
}

void add_noise_lines(CsvTable& t, const std::string& preset, int n_boids,
                     const std::vector<PresetPoint>& points) {
  const double density = n_boids / 400.0;
  const std::vector<sweep::Bracket> brackets = preset_brackets(points, "d_align");
  const struct {
    const char* name;
    const char* below;
    const char* above;
  } lines[] = {{"gas_end", "gas", ""}, {"bullet_start", "", "bullet"}};
  for (const auto& line : lines)
    for (const ScalingPoint& p : scaling_points(brackets, line.below, line.above))
      t.add({preset, std::to_string(n_boids), csv_number(density), csv_number(p.value),
             csv_number(p.value / density), line.name, csv_number(p.lo), csv_number(p.hi)});
}

void make_noise(const PaperContext& ctx) {
  CsvTable lines({"preset", "n_boids", "density", "noise_rot", "noise_per_density", "line",
                  "d_align_lo", "d_align_hi"});
  std::vector<std::pair<CsvTable, CsvTable>> diagrams;
  for (const std::string& preset : noise_presets()) {
    const std::vector<PresetRun> runs = run_preset(ctx, preset);
    check_diagram_shape(preset, runs);
    const std::vector<PresetPoint> points = preset_points(runs);
    diagrams.emplace_back(diagram_table(preset, points), diagram_transitions(preset, points));
    const int n_boids = runs.empty() ? 0 : static_cast<int>(runs.front().record.param("n_boids"));
    add_noise_lines(lines, preset, n_boids, points);
  }
  const fs::path dir = ctx.figure_dir("noise");
  fs::create_directories(dir);
  for (std::size_t i = 0; i < diagrams.size(); ++i) {
    diagrams[i].first.write(dir / (noise_presets()[i] + ".csv"));
    diagrams[i].second.write(dir / (noise_presets()[i] + "_transitions.csv"));
  }
  lines.write(dir / "lines.csv");
  run_plot_script(ctx.tools, "plot_noise.py", {dir.string()});
}

}  // namespace boidloop::cli
