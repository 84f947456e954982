#include "cli/paper_theory.hpp"

#include <cmath>
#include <map>

#include "analysis/linear_theory.hpp"
#include "analysis/mode_measurement.hpp"
#include "core/model.hpp"
#include "io/gsd.hpp"
#include "io/modes_csv.hpp"
#include "io/run_files.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {

// The frames of the run's trajectory, as the pressure response needs them.
std::vector<FrameModes> read_frames(const fs::path& dir, const Params& p) {
  const io::GsdReader in(io::RunFiles(dir).trajectory().string());
  const Model model = derive(p);
  std::vector<FrameModes> frames;
  for (std::int64_t k = 0; k < in.n_frames(); ++k) {
    const State s = in.read_state(k);
    frames.push_back(frame_modes(model, s, static_cast<double>(s.step) * p.dt));
  }
  return frames;
}

// Mean and standard deviation (n - 1) of the finite values.
struct Spread {
  double mean = std::nan(""), sd = std::nan("");
  int n = 0;
};

Spread spread(const std::vector<double>& v) {
  Spread s;
  double sum = 0, sum2 = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, sum2 += x * x, ++s.n;
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  s.sd = s.n > 1 ? std::sqrt(std::max(0.0, (sum2 - s.n * s.mean * s.mean) / (s.n - 1))) : 0.0;
  return s;
}

// What sets.csv keeps of one run: its tension and the fastest-growing mode's numbers.
struct RunSummary {
  double tension = 0, fastest_m = std::nan(""), fastest_gamma = std::nan("");
  double fastest_phase_velocity = std::nan(""), fastest_beta = std::nan("");
  double fastest_delta = std::nan(""), fastest_solver_gamma = std::nan("");
  double beta_mean = std::nan(""), delta_mean = std::nan("");  // over the growing modes
};

RunSummary summarise(const RunModes& rm) {
  RunSummary s;
  s.tension = rm.tension;
  std::vector<double> betas, deltas;
  const ModeMeasurement* best = nullptr;
  for (const ModeMeasurement& m : rm.modes) {
    if (!m.growth.growth) continue;
    betas.push_back(m.response.beta);
    deltas.push_back(m.response.delta);
    if (best == nullptr || m.growth.gamma > best->growth.gamma) best = &m;
  }
  s.beta_mean = spread(betas).mean;
  s.delta_mean = spread(deltas).mean;
  if (best != nullptr) {
    s.fastest_m = best->m;
    s.fastest_gamma = best->growth.gamma;
    s.fastest_phase_velocity = best->along_flow;
    s.fastest_beta = best->response.beta;
    s.fastest_delta = best->response.delta;
    s.fastest_solver_gamma = best->solver.growth();
  }
  return s;
}

void add_mode_rows(CsvTable& t, const PresetRun& run, const Params& p, const RunModes& rm) {
  for (const ModeMeasurement& m : rm.modes) {
    const double k = m.m / rm.radius;
    t.add({std::to_string(run.index),
           std::to_string(run.replica),
           csv_number(p.mass_ratio),
           csv_number(p.alpha_bend),
           std::to_string(m.m),
           m.growth.growth ? "1" : "0",
           csv_number(m.growth.gamma),
           csv_number(m.growth.gamma_err),
           csv_number(m.t0),
           csv_number(m.t1),
           csv_number(m.rotation),
           csv_number(m.wave.omega_ccw),
           csv_number(m.wave.amp_ccw),
           csv_number(m.wave.omega_cw),
           csv_number(m.wave.amp_cw),
           csv_number(m.phase_velocity),
           csv_number(m.along_flow),
           csv_number(std::sqrt(theory::omega2(p, k)) / k),
           csv_number(m.response.beta),
           csv_number(m.response.delta),
           csv_number(m.delta_eq28),
           std::to_string(m.frames),
           csv_number(m.solver.growth()),
           csv_number(m.solver.omega()),
           csv_number(m.gamma_eq30)});
  }
}

CsvTable sets_table(const std::vector<PresetRun>& runs, const std::vector<Params>& params,
                    const std::vector<RunSummary>& sums) {
  CsvTable t({"set",
              "mass_ratio",
              "alpha_bend",
              "seeds",
              "tension",
              "tension_sd",
              "tension_A7",
              "beta",
              "beta_sd",
              "delta",
              "delta_sd",
              "fastest_m",
              "fastest_m_sd",
              "fastest_gamma",
              "fastest_gamma_sd",
              "fastest_solver_gamma",
              "fastest_solver_gamma_sd",
              "fastest_phase_velocity",
              "fastest_phase_velocity_sd",
              "k_crit_R_eq25",
              "growing_runs"});
  std::map<int, std::vector<std::size_t>> by_set;
  for (std::size_t i = 0; i < runs.size(); ++i) by_set[runs[i].index].push_back(i);
  for (const auto& [set, members] : by_set) {
    auto column = [&](double RunSummary::*field) {
      std::vector<double> v;
      for (std::size_t i : members) v.push_back(sums[i].*field);
      return spread(v);
    };
    const Params& p = params[members.front()];
    const Spread tn = column(&RunSummary::tension), b = column(&RunSummary::beta_mean);
    const Spread d = column(&RunSummary::delta_mean), fm = column(&RunSummary::fastest_m);
    const Spread fg = column(&RunSummary::fastest_gamma);
    const Spread fs = column(&RunSummary::fastest_solver_gamma);
    const Spread fv = column(&RunSummary::fastest_phase_velocity);
    t.add({std::to_string(set),      csv_number(p.mass_ratio),
           csv_number(p.alpha_bend), std::to_string(members.size()),
           csv_number(tn.mean),      csv_number(tn.sd),
           csv_number(tension(p)),   csv_number(b.mean),
           csv_number(b.sd),         csv_number(d.mean),
           csv_number(d.sd),         csv_number(fm.mean),
           csv_number(fm.sd),        csv_number(fg.mean),
           csv_number(fg.sd),        csv_number(fs.mean),
           csv_number(fs.sd),        csv_number(fv.mean),
           csv_number(fv.sd),        csv_number(theory::k_crit(p)),
           std::to_string(fm.n)});
  }
  return t;
}

}  // namespace

CsvTable corrections_table(const Params& p) {
  CsvTable t({"m", "omega_eq22", "continuum_over_eq22", "inextensible_factor",
              "nodes_over_continuum", "damped_over_undamped", "growth", "phase_velocity",
              "phase_velocity_eq24"});
  const theory::Ring ring = theory::ring_with_tension(p, tension(p));
  theory::Ring undamped = ring;
  undamped.gamma_damp = 0;
  const theory::Ring continuum = theory::refined(undamped, 64);
  for (int m = 2; m <= 40; ++m) {
    const double w22 = std::sqrt(theory::omega2(p, m)), m2 = 1.0 * m * m;
    const double wc = theory::ring_modes(continuum, m).bend_ccw.omega();
    const double wu = theory::ring_modes(undamped, m).bend_ccw.omega();
    const theory::Root damped = theory::ring_modes(ring, m).bend_ccw;
    t.add({std::to_string(m), csv_number(w22), csv_number(wc / w22),
           csv_number(std::sqrt((m2 - 1) * (m2 - 1) / (m2 * (m2 + 1)))), csv_number(wu / wc),
           csv_number(damped.omega() / wu), csv_number(damped.growth()),
           csv_number(damped.omega() * ring.radius / m), csv_number(theory::phase_velocity(p, m))});
  }
  return t;
}

ModeSeries read_mode_series(const fs::path& dir) {
  return io::read_modes_csv(io::RunFiles(dir).modes().string());
}

void make_theory(const PaperContext& ctx) {
  const std::vector<PresetRun> runs = run_preset(ctx, "theory");
  CsvTable modes({"set",
                  "replica",
                  "mass_ratio",
                  "alpha_bend",
                  "m",
                  "growth",
                  "gamma",
                  "gamma_err",
                  "t_start",
                  "t_end",
                  "loop_rotation",
                  "omega_ccw",
                  "amp_ccw",
                  "omega_cw",
                  "amp_cw",
                  "phase_velocity",
                  "along_flow",
                  "phase_velocity_eq24_A7",
                  "beta",
                  "delta",
                  "delta_eq28",
                  "frames",
                  "solver_gamma",
                  "solver_omega",
                  "gamma_eq30"});
  CsvTable tensions({"set", "replica", "mass_ratio", "alpha_bend", "tension", "tension_A7"});
  std::vector<Params> params;
  std::vector<RunSummary> sums;
  for (const PresetRun& run : runs) {
    const Params p = io::RunFiles(run.record.dir).read_config();
    const double flow = run.record.numbers.value("boid_tangential", 0.0);
    const RunModes rm = measure_modes(p, read_mode_series(run.record.dir),
                                      read_frames(run.record.dir, p), flow < 0 ? -1 : 1);
    add_mode_rows(modes, run, p, rm);
    tensions.add({std::to_string(run.index), std::to_string(run.replica), csv_number(p.mass_ratio),
                  csv_number(p.alpha_bend), csv_number(rm.tension), csv_number(tension(p))});
    params.push_back(p);
    sums.push_back(summarise(rm));
  }
  const fs::path dir = ctx.figure_dir("theory");
  fs::create_directories(dir);
  modes.write(dir / "per_mode.csv");
  tensions.write(dir / "tension.csv");
  sets_table(runs, params, sums).write(dir / "sets.csv");
  corrections_table(Params{}).write(dir / "corrections.csv");
  run_plot_script(ctx.tools, "plot_theory.py", {dir.string()});
}

}  // namespace boidloop::cli
