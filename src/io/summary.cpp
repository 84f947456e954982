#include "io/summary.hpp"

#include <cmath>
#include <numbers>

#include "analysis/linear_theory.hpp"
#include "core/simulation.hpp"
#include "io/loop_profile.hpp"
#include "io/params_json.hpp"

namespace boidloop::io {

namespace {
// JSON has no NaN or infinity; an undefined number is null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

nlohmann::json derived_json(const Params& p) {
  const LoopProfile loop = loop_profile(p);
  const Model m = derive(p, loop);
  const double k = theory::k_crit(p);
  return {
      {"m_boid", m.m_boid},
      {"m_node", m.m_node},
      {"delta_s", m.delta_s},
      {"k_s", m.k_s},
      {"m_node_min", m.m_node_min()},
      {"k_s_max", m.k_s_max()},
      {"alpha_bend_max", m.alpha_bend_max()},
      {"tension_T", tension(p)},
      {"line_density_mu", line_density(p)},
      {"compression_speed_v_c", compression_speed(p)},
      {"steps", steps_for(p.t_max, p.dt)},
      {"max_stable_dt", number(max_stable_dt(p, loop))},
      {"k_crit_R_eq25", number(k)},
      {"lambda_crit_over_R_eq25", number(2 * std::numbers::pi / k)},
      {"lambda_crit_over_R_eq27", theory::lambda_crit_eq27(p)},
  };
}

nlohmann::json constraints_json(const Params& p) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : check(p, loop_profile(p))) {
    const char* verdict = c.ok ? "ok" : (c.severity == Severity::hard ? "fail" : "warn");
    list.push_back({{"id", c.id},
                    {"description", c.description},
                    {"value", number(c.value)},
                    {"limit", number(c.limit)},
                    {"bound", c.upper ? "upper" : "lower"},
                    {"severity", c.severity == Severity::hard ? "hard" : "soft"},
                    {"verdict", verdict}});
  }
  return list;
}

nlohmann::json observables_json(const Observables& o) {
  return {{"mean_speed", number(o.mean_speed)},
          {"polarization", number(o.polarization)},
          {"boid_tangential", number(o.boid_tangential)},
          {"rotation", o.rotation},
          {"angular_momentum", number(o.angular_momentum)},
          {"dispersion", number(o.dispersion)},
          {"node_tangential", number(o.node_tangential)},
          {"perimeter", number(o.perimeter)},
          {"perimeter_over_2piR", number(o.perimeter_ratio)},
          {"area", number(o.area)},
          {"area_over_piR2", number(o.area_ratio)},
          {"border_fraction", number(o.border_fraction)},
          {"max_spring_strain", number(o.max_spring_strain)},
          {"escaped", o.escaped},
          {"centroid_vx", number(o.centroid_vx)},
          {"centroid_vy", number(o.centroid_vy)},
          {"node_spin", number(o.node_spin)},
          {"loop_crossed", o.loop_crossed}};
}

namespace {
nlohmann::json growth_json(const GrowthFit& g) {
  return {{"growth", g.growth},
          {"gamma_tR", number(g.gamma)},
          {"gamma_err", number(g.gamma_err)},
          {"t_start", number(g.t_start)},
          {"t_end", number(g.t_end)},
          {"r2", number(g.r2)},
          {"reason", g.reason}};
}

nlohmann::json locomotion_json(const Locomotion& l) {
  const PersistenceFit& f = l.fit;
  return {{"mean_centroid_speed", number(l.mean_centroid_speed)},
          {"net_displacement", number(l.net_displacement)},
          {"displacement", {number(l.displacement_x), number(l.displacement_y)}},
          {"rotation_rate", number(l.rotation_rate)},
          {"msd", {{"lag", l.msd.lag}, {"msd", l.msd.msd}, {"pairs", l.msd.pairs}}},
          {"msd_fit",
           {{"ok", f.ok},
            {"tau_p", f.ok ? number(f.tau_p) : nlohmann::json()},
            {"v_p", f.ok ? number(f.v_p) : nlohmann::json()},
            {"d_eff", f.ok ? number(f.d_eff) : nlohmann::json()},
            {"rms_relative_residual", f.ok ? number(f.rms_relative_residual) : nlohmann::json()},
            {"n_lags", f.n_lags},
            {"lag_min", number(f.lag_min)},
            {"lag_max", number(f.lag_max)},
            {"reason", f.reason}}}};
}
}  // namespace

nlohmann::json classification_json(const Classification& c) {
  const ClassifyThresholds& t = c.thresholds;
  return {{"flock", c.flock},
          {"boundary", c.boundary},
          {"sprocket_m", c.sprocket_m},
          {"boundary_rotating", c.boundary_rotating},
          {"reason", c.reason},
          {"numbers",
           {{"t_start", c.t_start},
            {"t_end", c.t_end},
            {"n_samples", c.n_samples},
            {"max_escaped", c.max_escaped},
            {"polarization", number(c.polarization)},
            {"dispersion", number(c.dispersion)},
            {"boid_tangential", number(c.boid_tangential)},
            {"angular_momentum", number(c.angular_momentum)},
            {"node_tangential", number(c.node_tangential)},
            {"border_fraction", number(c.border_fraction)},
            {"dominant_m", c.dominant_m},
            {"dominant_relative", number(c.dominant_relative)},
            {"second_relative", number(c.second_relative)}}},
          {"thresholds",
           {{"gas_polarization", t.gas_polarization},
            {"bullet_dispersion", t.bullet_dispersion},
            {"bullet_polarization", t.bullet_polarization},
            {"sloshing_polarization", t.sloshing_polarization},
            {"circulating_tangential", t.circulating_tangential},
            {"circulating_border", t.circulating_border},
            {"circle_max", t.circle_max},
            {"sprocket_min", t.sprocket_min},
            {"sprocket_dominance", t.sprocket_dominance},
            {"rotating_tangential", t.rotating_tangential},
            {"min_duration", t.min_duration},
            {"min_samples", t.min_samples}}}};
}

nlohmann::json analysis_json(const RunAnalysis& a) {
  const WindowMeans& w = a.means;
  return {{"window", {{"t_start", w.t_start}, {"t_end", w.t_end}, {"n_samples", w.n_samples}}},
          {"averages", observables_json(w.obs)},
          {"band_3_7", number(w.band_3_7)},
          {"band_10_20", number(w.band_10_20)},
          {"classification", classification_json(a.classification)},
          {"dominant_mode",
           {{"m", a.dominant.m},
            {"amplitude_over_R", number(a.dominant.amplitude)},
            {"relative", number(a.dominant.relative)}}},
          {"loop_crossed_at", number(a.loop_crossed_at)},
          {"locomotion", locomotion_json(a.locomotion)},
          {"growth_3_7", growth_json(a.growth_3_7)},
          {"growth_10_20", growth_json(a.growth_10_20)},
          {"linear_theory",
           {{"k_crit_R", number(a.theory.k_crit_R)},
            {"lambda_crit_over_R", number(a.theory.lambda_crit_over_R)},
            {"lambda_crit_over_R_eq27", number(a.theory.lambda_crit_eq27)},
            {"delta_lag_from_growth_3_7", number(a.theory.delta_lag_3_7)},
            {"delta_lag_from_growth_10_20", number(a.theory.delta_lag_10_20)}}}};
}

nlohmann::json summary_json(const Params& p, const RunInfo& run, const Observables& final_obs,
                            const Profile& profile, const RunAnalysis& analysis) {
  nlohmann::json phases = nlohmann::json::object();
  for (int k = 0; k < static_cast<int>(Phase::count); ++k)
    phases[std::string(kPhaseNames[k])] = profile.seconds(static_cast<Phase>(k));
  return {
      {"version", BOIDLOOP_VERSION},
      {"status", to_string(run.status)},
      {"message", run.message},
      {"seed", p.seed},
      {"threads", run.threads},
      {"init", run.init.empty() ? "appendix_a1" : run.init},
      {"params", params_json(p)},
      {"derived", derived_json(p)},
      {"constraints", constraints_json(p)},
      {"steps", run.steps},
      {"t", run.t},
      {"wall_seconds", run.wall_seconds},
      {"steps_per_second", run.wall_seconds > 0 ? run.steps / run.wall_seconds : 0.0},
      {"profile_seconds", phases},
      {"final", observables_json(final_obs)},
      {"analysis", analysis_json(analysis)},
  };
}

}  // namespace boidloop::io
