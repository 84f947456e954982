#include "cli/paper_runs.hpp"

#include <cstdio>
#include <optional>

#include "cli/progress.hpp"
#include "io/run_files.hpp"
#include "sweep/sweep.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

// The sweep's row of a failed run names its message; the run directory keeps the rest.
std::string failure_message(const fs::path& dir) {
  return "run " + dir.string() +
         " did not complete (see its summary.json, or the status and message columns of " +
         io::SweepFiles(dir.parent_path()).results_csv().string() + ")";
}

}  // namespace

std::vector<PresetRun> run_preset(const PaperContext& ctx, const std::string& name) {
  const fs::path preset = ctx.preset(name);
  std::error_code ec;
  if (!fs::is_regular_file(preset, ec))
    throw PaperError("preset " + preset.string() + " is missing");
  const sweep::SweepSpec spec = sweep::read_sweep_spec(preset.string());
  const fs::path out = ctx.runs_dir() / name;
  sweep::SweepOptions so;
  so.out = out.string();
  so.jobs = ctx.jobs;
  // Always resume: the runs already finished in `out` are kept and only the others are run, so
  // a figure can be made again (or after a kill) at the cost of its missing runs alone.
  so.resume = true;
  so.quiet = ctx.quiet;
  std::optional<ProgressBar> bar;
  so.progress = [&](int done, int todo) {
    if (!bar || done == 0) bar.emplace(todo, name + " runs", !ctx.quiet);  // each round anew
    bar->update(done);
    if (done == todo) bar->finish(done);
  };
  const sweep::SweepReport report = sweep::run_sweep(spec, so);

  std::vector<PresetRun> runs;
  for (const sweep::RunPoint& point : report.runs) {
    const fs::path dir = out / point.dir_name;
    if (!sweep::run_dir_complete(dir)) throw PaperError(failure_message(dir));
    PresetRun run;
    run.index = point.index;
    run.replica = point.replica;
    run.varied = point.varied;
    run.refined = point.index >= sweep::point_count(spec);
    try {
      run.record = read_run_record(dir);
    } catch (const std::runtime_error& e) {
      throw PaperError(e.what());
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace boidloop::cli
