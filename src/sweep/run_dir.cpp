#include "sweep/run_dir.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "analysis/mode_series.hpp"
#include "analysis/run_analysis.hpp"
#include "analysis/timeseries.hpp"
#include "core/checks.hpp"
#include "core/errors.hpp"
#include "core/params_toml.hpp"
#include "core/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/frame_log.hpp"
#include "io/gsd.hpp"
#include "io/loop_profile.hpp"
#include "io/modes_csv.hpp"
#include "io/run_files.hpp"
#include "io/staged_dir.hpp"
#include "io/state_csv.hpp"
#include "io/timeseries_csv.hpp"
#include "render/snapshot.hpp"

namespace boidloop::sweep {

namespace fs = std::filesystem;

namespace {

struct Simulated {
  io::RunInfo info;
  State last_good;  // the state written as final_state.csv and checkpoint.bin
};

// Copies the frames of `from` before step `first` that the run which did not stop would have
// written (multiples of gsd_every) into `gsd`, when `from` ends at the start state bit for bit;
// false, copying nothing, when it does not (another run's file, or none).
bool copy_prior_frames(const std::string& from, const State& start, const Params& p,
                       io::GsdWriter& gsd) {
  std::error_code ec;
  if (from.empty() || !fs::is_regular_file(from, ec)) return false;
  const io::GsdReader in(from);
  if (in.n_frames() == 0 || in.incomplete_frames() > 0) return false;  // a cut file is not it
  const State end = in.read_state(-1);
  if (end.step != start.step || end.x != start.x || end.y != start.y || end.vx != start.vx ||
      end.vy != start.vy || end.nx != start.nx || end.ny != start.ny || end.ux != start.ux ||
      end.uy != start.uy)
    return false;
  for (std::int64_t k = 0; k + 1 < in.n_frames(); ++k) {
    const io::GsdFrame f = in.read_frame(k);
    if (f.state.step < start.step && f.state.step % p.gsd_every == 0)
      gsd.write_frame(f.state, f.time, f.log);
  }
  return true;
}

// The samples of a restart's history that the run which did not stop holds: those before the
// start on the sampling or the frame grid (the last sample of the stopped run, at its end, is
// on neither unless the end is).
void append_history(TimeSeries& ts, const std::vector<ClassifySample>& history, std::int64_t first,
                    const Params& p) {
  for (const ClassifySample& h : history) {
    const bool on_grid =
        h.step % p.sample_every == 0 || (p.gsd_every > 0 && h.step % p.gsd_every == 0);
    if (h.step < first && on_grid) ts.append(h);
  }
}

// The samples of the modes.csv beside a restart's trajectory (the run that stopped) that the
// time series' history holds (the same steps, before `first`): a continued run's modes.csv then
// is that of the run that did not stop. Nothing when the file is missing or does not hold them
// all (another run's, or one written before modes were recorded).
void append_mode_history(ModeSeries& ms, const TimeSeries& ts, const std::string& trajectory,
                         std::int64_t first) {
  std::error_code ec;
  if (trajectory.empty() || ts.empty()) return;
  const fs::path path = io::RunFiles(fs::path(trajectory).parent_path()).modes();
  if (!fs::is_regular_file(path, ec)) return;
  ModeSeries prior(ms.m_max());
  try {
    prior = io::read_modes_csv(path.string());
  } catch (const InputError&) {
    return;
  }
  if (prior.m_max() != ms.m_max()) return;
  std::vector<ModeSample> kept;
  std::size_t k = 0;
  for (const ClassifySample& h : ts.samples()) {
    if (h.step >= first) break;
    while (k < prior.samples().size() && prior.samples()[k].step < h.step) ++k;
    if (k == prior.samples().size() || prior.samples()[k].step != h.step) return;
    kept.push_back(prior.samples()[k]);
  }
  for (ModeSample& s : kept) ms.append(std::move(s));
}

// Steps from the start state to round(t_max/dt); samples and frames fall on multiples of
// sample_every and gsd_every counted from step 0, so a restarted run records what the
// uninterrupted one would have. A run without a past also records its first step; one with a
// past (`continued`, `frames_continued`) has it already where the grid has it.
Simulated simulate(Simulation& sim, TimeSeries& ts, ModeSeries& ms, io::GsdWriter* gsd,
                   bool continued, bool frames_continued, const RunDirOptions& o) {
  const Params& p = sim.params();
  const std::int64_t end = steps_for(p.t_max, p.dt);
  const std::int64_t first = sim.step_count();
  Simulated r;
  r.info.threads = sim.threads();
  const auto t0 = std::chrono::steady_clock::now();
  auto record = [&](bool last) {
    const std::int64_t step = sim.step_count();
    const bool at_first = step == first;
    const bool sample = step % p.sample_every == 0 || last || (at_first && !continued);
    const bool frame = gsd && (step % p.gsd_every == 0 || last || (at_first && !frames_continued));
    if (!sample && !frame) return;
    const State& s = sim.state();  // rebuilt only here, not every step
    ts.record(s, p.dt);
    ms.record(s, p.dt);
    r.last_good = s;
    if (frame)
      gsd->write_frame(s, sim.time(),
                       io::frame_log(ts.samples().back(), ms.samples().back(), *gsd));
    if (o.progress) o.progress(s.step - first);
  };
  r.last_good = sim.state();  // until a sample replaces it (a restart may not record its start)
  record(first == end);
  try {
    while (sim.step_count() < end) {
      sim.step();
      record(sim.step_count() == end);
    }
  } catch (const NonFiniteError& e) {
    r.info.status = io::RunStatus::failed;
    r.info.message = e.what();
  }
  r.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.info.steps = sim.step_count() - first;
  r.info.t = static_cast<double>(r.last_good.step) * p.dt;
  return r;
}

nlohmann::json write_outputs(const fs::path& dir, const Params& p, const Simulated& r,
                             const TimeSeries& ts, const ModeSeries& ms, const Profile& profile) {
  const io::RunFiles files(dir);
  io::write_file_atomic(files.timeseries(), io::timeseries_to_csv(ts));
  io::write_file_atomic(files.modes(), io::modes_to_csv(ms));
  io::write_file_atomic(files.final_state(), io::state_to_csv(r.last_good));
  io::write_checkpoint(files.checkpoint().string(), p, r.last_good, ts.samples());
  render::SnapshotStyle style;
  char label[64];
  std::snprintf(label, sizeof label, "t = %.1f t_R", r.info.t);
  style.label = label;
  render::write_png(r.last_good, style, files.final_png().string());
  // The summary goes last: its presence marks a finished run directory.
  const ObserveOptions opt{p.border_band};
  auto summary =
      io::summary_json(p, r.info, observe(r.last_good, opt), profile, analyze_run(p, ts.samples()));
  io::write_file_atomic(files.summary(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace

RunDirResult run_in_dir(const fs::path& target, const Params& p, std::optional<State> start,
                        const RunDirOptions& o) {
  io::StagedDir stage(target, o.existing, o.what.empty() ? target.string() : o.what,
                      io::RunFiles::is_run_file);
  const io::RunFiles files(stage.path());
  // The config first: a disk that cannot take a file shows before the first step.
  io::write_file_atomic(files.config(), params_toml(p));
  LoopProfile loop = io::loop_profile(p);
  Simulation sim =
      start ? Simulation(p, std::move(*start), std::move(loop)) : Simulation(p, std::move(loop));
  sim.set_threads(o.threads);
  const std::int64_t first = sim.state().step;
  TimeSeries ts(ObserveOptions{p.border_band});
  append_history(ts, o.history, first, p);
  std::optional<io::GsdWriter> gsd;
  bool frames_continued = false;
  if (p.gsd_every > 0) {
    gsd.emplace(files.trajectory().string(), false, io::gsd_writer_options(sim.model()));
    frames_continued = copy_prior_frames(o.history_trajectory, sim.state(), p, *gsd);
  }
  ModeSeries ms;  // a checkpoint keeps no modes: the history's come from the stopped run's file
  append_mode_history(ms, ts, o.history_trajectory, first);
  Simulated r =
      simulate(sim, ts, ms, gsd ? &*gsd : nullptr, !o.history.empty(), frames_continued, o);
  if (gsd) gsd->close();
  r.info.init = o.init;
  RunDirResult out;
  out.summary = write_outputs(stage.path(), p, r, ts, ms, sim.profile());
  stage.commit();
  out.info = r.info;
  out.first_step = first;
  out.last_step = r.last_good.step;
  return out;
}

bool run_dir_complete(const fs::path& dir) {
  return io::RunFiles(dir).complete();
}

}  // namespace boidloop::sweep
