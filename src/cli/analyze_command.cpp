#include "cli/analyze_command.hpp"

#include <cstdio>
#include <filesystem>

#include "analysis/run_analysis.hpp"
#include "analysis/timeseries.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/gsd.hpp"
#include "io/run_files.hpp"
#include "io/summary.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

CLI::App* add_analyze_command(CLI::App& app, AnalyzeOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Recompute a run's time averages, classification, dominant mode, growth rates and linear "
      "theory from its trajectory.gsd, with another window or other thresholds ([analysis] "
      "keys). Prints JSON; --write also stores it as RUN_DIR/analysis.json.");
  cmd->add_option("run_dir", o.run_dir, "a run directory (config.toml and trajectory.gsd)")
      ->required();
  cmd->add_option("--set", o.sets, "an [analysis] key, e.g. --set window=20 --set circle_max=0.03")
      ->type_name("KEY=VALUE");
  cmd->add_flag("--write", o.write, "also write RUN_DIR/analysis.json");
  cmd->footer(
      "Examples:\n"
      "  boidloop analyze runs/default\n"
      "  boidloop analyze runs/default --set window=25 --set sprocket_min=0.05 --write");
  return cmd;
}

int analyze_command(const AnalyzeOptions& o) {
  const fs::path dir = o.run_dir;
  const io::RunFiles files(dir);
  Params p = files.read_config();
  for (const auto& s : o.sets) {
    const std::string key = s.substr(0, s.find('='));
    const KeySpec* spec =
        find_key(key.substr(key.find('.') == std::string::npos ? 0 : key.find('.') + 1));
    if (spec != nullptr && spec->table != "analysis")
      throw io::ConfigError("--set " + s + ": analyze changes only [analysis] keys; '" +
                            std::string(spec->name) + "' is in [" + std::string(spec->table) +
                            "] and would need a new run");
    io::apply_override(p, s);
  }
  if (auto err = validate(p)) throw io::ConfigError(*err);

  const io::GsdReader reader(files.trajectory().string());
  reader.check_complete();  // a cut trajectory would be analysed without its end
  TimeSeries ts(ObserveOptions{p.border_band});
  for (std::int64_t k = 0; k < reader.n_frames(); ++k) ts.record(reader.read_state(k), p.dt);
  const RunAnalysis a = analyze_run(p, ts.samples());
  nlohmann::json j = io::analysis_json(a);
  j["frames"] = reader.n_frames();
  j["source"] = files.trajectory().string();
  const std::string text = j.dump(2) + "\n";
  std::fputs(text.c_str(), stdout);
  if (o.write) io::write_file_atomic(files.analysis(), text);
  return 0;
}

}  // namespace boidloop::cli
