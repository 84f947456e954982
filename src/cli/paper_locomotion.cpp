#include "cli/paper_locomotion.hpp"

#include "cli/paper_runs.hpp"

namespace boidloop::cli {

namespace {

// The case names of the preset's four points, in its order.
const char* const kCases[] = {"circulating", "bullet", "noisy_0.3", "noisy_1"};

std::string number_cell(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? csv_number(it->get<double>()) : std::string();
}

}  // namespace

std::vector<std::string> locomotion_row(const std::string& name, int replica,
                                        const std::string& flock, const nlohmann::json& loco) {
  const nlohmann::json fit = loco.value("msd_fit", nlohmann::json::object());
  return {name,
          std::to_string(replica),
          flock,
          number_cell(loco, "mean_centroid_speed"),
          number_cell(loco, "net_displacement"),
          number_cell(loco, "rotation_rate"),
          number_cell(fit, "tau_p"),
          number_cell(fit, "v_p"),
          number_cell(fit, "d_eff"),
          fit.value("ok", false) ? "true" : "false",
          fit.value("reason", std::string())};
}

void make_locomotion(const PaperContext& ctx) {
  CsvTable runs({"case", "replica", "flock", "mean_centroid_speed", "net_displacement",
                 "rotation_rate", "tau_p", "v_p", "d_eff", "fit_ok", "reason"});
  CsvTable msd({"case", "replica", "lag", "msd"});
  for (const PresetRun& run : run_preset(ctx, "locomotion")) {
    const std::string name = run.index < 4 ? kCases[run.index] : std::to_string(run.index);
    const nlohmann::json& loco = run.record.locomotion;
    runs.add(locomotion_row(name, run.replica, run.record.flock, loco));
    const nlohmann::json curve = loco.value("msd", nlohmann::json::object());
    const auto lags = curve.value("lag", std::vector<double>{});
    const auto values = curve.value("msd", std::vector<double>{});
    for (std::size_t i = 0; i < lags.size() && i < values.size(); ++i)
      msd.add({name, std::to_string(run.replica), csv_number(lags[i]), csv_number(values[i])});
  }
  const std::filesystem::path dir = ctx.figure_dir("locomotion");
  std::filesystem::create_directories(dir);
  runs.write(dir / "runs.csv");
  msd.write(dir / "msd.csv");
  run_plot_script(ctx.tools, "plot_locomotion.py", {dir.string()});
}

}  // namespace boidloop::cli
