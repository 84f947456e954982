#include "analysis/mode_measurement.hpp"

#include <cmath>

#include "analysis/loop_tension.hpp"
#include "core/model.hpp"

namespace boidloop {

namespace {

// The samples of `t` (and `c`) in [t0, t1].
void restrict_to(const std::vector<double>& t, const std::vector<std::complex<double>>& c,
                 double t0, double t1, std::vector<double>& tw,
                 std::vector<std::complex<double>>& cw) {
  for (std::size_t j = 0; j < t.size(); ++j)
    if (t[j] >= t0 && t[j] <= t1) tw.push_back(t[j]), cw.push_back(c[j]);
}

// Eq. (30) with the measured T and beta: delta T k^2 / (2 mu omega), omega from Eq. (24).
double growth_eq30(const Params& p, double k, double tension, double beta, double delta) {
  const double mu = line_density(p);
  const double w2 = (p.alpha_bend * k * k * k * k + tension * (1 - beta) * k * k) / mu;
  return w2 > 0 ? delta * tension * k * k / (2 * mu * std::sqrt(w2)) : std::nan("");
}

ModeMeasurement measure_one(const Params& p, const ModeSeries& series,
                            const std::vector<FrameModes>& frames, const RunModes& run, int m,
                            int flow) {
  ModeMeasurement out;
  out.m = m;
  const std::vector<double> t = series.times();
  const std::vector<std::complex<double>> c = series.series(m);
  const ModeWave whole = wave_frequencies(t, c);
  out.growth = mode_growth(t, c, whole.dominant());
  out.t0 = out.growth.growth ? out.growth.t_start : t.front();
  out.t1 = out.growth.growth ? out.growth.t_end : t.back();
  std::vector<double> tw;
  std::vector<std::complex<double>> cw;
  restrict_to(t, c, out.t0, out.t1, tw, cw);
  out.rotation = series.mean_rotation(out.t0, out.t1);
  out.wave = wave_frequencies(tw, cw);
  out.wave.omega_ccw -= m * out.rotation;
  out.wave.omega_cw -= m * out.rotation;
  out.omega = out.wave.dominant();
  out.phase_velocity = out.omega * run.radius / m;
  out.along_flow = out.phase_velocity * flow;
  std::vector<std::complex<double>> pw, ww;
  for (const FrameModes& f : frames)
    if (f.t >= out.t0 && f.t <= out.t1 && static_cast<std::size_t>(m) < f.w.size())
      ww.push_back(f.w[m]), pw.push_back(f.p[m]);
  out.frames = static_cast<int>(ww.size());
  const double k = m / run.radius;
  out.response = pressure_response(pw, ww, run.tension, k, out.omega);
  out.delta_eq28 = out.response.delta * (1.0 - out.along_flow >= 0 ? 1.0 : -1.0);  // v0 = 1
  const theory::Closure closure{out.response.beta, out.response.delta, run.tension};
  const theory::ModeRoots roots =
      theory::ring_modes(theory::ring_with_tension(p, run.tension), m, closure);
  out.solver = out.omega >= 0 ? roots.bend_ccw : roots.bend_cw;
  out.gamma_eq30 = growth_eq30(p, k, run.tension, out.response.beta, out.response.delta);
  return out;
}

}  // namespace

FrameModes frame_modes(const Model& model, const State& s, double t, int m_max) {
  return {t, displacement_modes(s, m_max), pressure_modes(model, s, m_max),
          spring_tension(model, s)};
}

RunModes measure_modes(const Params& p, const ModeSeries& series,
                       const std::vector<FrameModes>& frames, int flow_sign, int m_lo, int m_hi) {
  RunModes run;
  if (series.samples().size() < 8) return run;
  double sum_tension = 0, radius = 0;
  for (const FrameModes& f : frames) sum_tension += f.tension;
  run.tension = frames.empty() ? tension(p) : sum_tension / frames.size();
  for (const ModeSample& s : series.samples()) radius += s.c.empty() ? 1.0 : s.c[0].real();
  run.radius = radius / series.samples().size();
  const int flow = flow_sign < 0 ? -1 : 1;
  for (int m = m_lo; m <= m_hi && m <= series.m_max(); ++m)
    run.modes.push_back(measure_one(p, series, frames, run, m, flow));
  return run;
}

}  // namespace boidloop
