#include "io/summary.hpp"

#include <cmath>
#include <numbers>

#include "analysis/linear_theory.hpp"
#include "core/simulation.hpp"

namespace boidloop::io {

nlohmann::json params_json(const Params& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& spec : key_specs()) {
    if (spec.type == KeyType::choice)
      j[std::string(spec.name)] = get_text(p, spec.name);
    else if (spec.name == "seed")
      j["seed"] = p.seed;
    else if (spec.type == KeyType::integer)
      j[std::string(spec.name)] = static_cast<long long>(get_number(p, spec.name));
    else
      j[std::string(spec.name)] = get_number(p, spec.name);
  }
  return j;
}

namespace {
// JSON has no NaN or infinity; an undefined number is null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

nlohmann::json derived_json(const Params& p) {
  const Model m = derive(p);
  const double k = theory::k_crit(p);
  return {
      {"m_boid", m.m_boid},
      {"m_node", m.m_node},
      {"delta_s", m.delta_s},
      {"k_s", m.k_s},
      {"tension_T", tension(p)},
      {"line_density_mu", line_density(p)},
      {"compression_speed_v_c", compression_speed(p)},
      {"steps", steps_for(p.t_max, p.dt)},
      {"max_stable_dt", number(max_stable_dt(p))},
      {"k_crit_R_eq25", number(k)},
      {"lambda_crit_over_R_eq25", number(2 * std::numbers::pi / k)},
      {"lambda_crit_over_R_eq27", theory::lambda_crit_eq27(p)},
  };
}

nlohmann::json constraints_json(const Params& p) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : check(p)) {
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
  return {{"mean_speed", o.mean_speed},
          {"polarization", o.polarization},
          {"boid_tangential", o.boid_tangential},
          {"node_tangential", o.node_tangential},
          {"perimeter", o.perimeter},
          {"perimeter_over_2piR", o.perimeter / (2 * std::numbers::pi)},
          {"area", o.area},
          {"escaped", o.escaped}};
}

nlohmann::json summary_json(const Params& p, const RunInfo& run, const Observables& final_obs,
                            const Profile& profile) {
  nlohmann::json phases = nlohmann::json::object();
  for (int k = 0; k < static_cast<int>(Phase::count); ++k)
    phases[std::string(kPhaseNames[k])] = profile.seconds(static_cast<Phase>(k));
  return {
      {"version", BOIDLOOP_VERSION},
      {"status", run.status},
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
  };
}

}  // namespace boidloop::io
