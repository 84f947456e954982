#include "cli/info_command.hpp"

#include <cstdio>
#include <numbers>
#include <sstream>

#include "analysis/linear_theory.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "io/loop_profile.hpp"
#include "io/summary.hpp"

namespace boidloop::cli {

CLI::App* add_info_command(CLI::App& app, InfoOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Show every parameter of a config with its paper symbol and range, the derived quantities, "
      "each constraint of the Appendix with its verdict, and the linear theory of Sec. III C.");
  add_config_options(*cmd, o.config);
  cmd->add_flag("--json", o.json,
                "print the same as JSON, with every key's description under \"keys\"");
  cmd->add_flag("--schema", o.schema,
                "print a JSON Schema of a config file (for editors that check TOML against one)");
  cmd->add_flag("--markdown", o.markdown,
                "print the table of every key as Markdown (the README's \"Configuration keys\")");
  return cmd;
}

namespace {
void row(std::ostringstream& os, const char* name, double v, const char* note = "") {
  char buf[160];
  std::snprintf(buf, sizeof buf, "  %-26s %-14.6g %s\n", name, v, note);
  os << buf;
}
}  // namespace

std::string info_text(const Params& p) {
  std::ostringstream os;
  char buf[256];
  os << "Parameters (units R = v0 = M_boids = 1)\n";
  for (const auto& s : key_specs()) {
    std::snprintf(buf, sizeof buf, "  [%-5s] %-13s = %-14s %-28s %s; %s\n",
                  std::string(s.table).c_str(), std::string(s.name).c_str(),
                  clip_text(get_text(p, s), 40).c_str(), symbol_with_unit(s).c_str(),
                  meaning_with_equation(s).c_str(), describe_range(s).c_str());
    os << buf;
  }
  const LoopProfile loop = io::loop_profile(p);
  const Model m = derive(p, loop);
  os << "\nDerived\n";
  row(os, "m_boid", m.m_boid, "M_boids / N_boids");
  row(os, "m_node", m.m_node, "M_nodes / N_nodes");
  row(os, "delta_s", m.delta_s, "2 pi R / N_nodes, spring rest length");
  row(os, "k_s", m.k_s, "k_spring m_node");
  if (m.profiled()) {
    row(os, "lightest node", m.m_node_min(), "min of m_node f_mass(s_i), mass_profile");
    row(os, "stiffest spring", m.k_s_max(), "max of k_s f_spring, k_spring_profile");
    row(os, "largest alpha_i", m.alpha_bend_max(), "max of alpha_bend f_bend, alpha_bend_profile");
  }
  row(os, "tension T", tension(p), "M_boids v0^2 / (2 pi R), Eq. (A7)");
  row(os, "line density mu", line_density(p), "M_nodes / (2 pi R)");
  row(os, "compression speed v_c", compression_speed(p), "Eq. (A2)");
  row(os, "steps", static_cast<double>(steps_for(p.t_max, p.dt)), "round(t_max / dt)");
  row(os, "max stable dt", max_stable_dt(p, loop), to_string(p.integrator).data());

  os << "\nConstraints\n";
  for (const auto& c : check(p, loop)) {
    const char* verdict = c.ok ? "ok" : (c.severity == Severity::hard ? "FAIL" : "warn");
    std::snprintf(buf, sizeof buf, "  %-4s %-14s %-11.4g %s %-11.4g %s\n", verdict, c.id.c_str(),
                  c.value, c.upper ? "< " : ">=", c.limit, c.description.c_str());
    os << buf;
  }

  os << "\nLinear theory, Sec. III C\n";
  const double k = theory::k_crit(p);
  row(os, "k_crit R", k, "Eq. (25), beta_swim = 0");
  row(os, "lambda_crit / R", 2 * std::numbers::pi / k, "2 pi / k_crit, Eq. (25)");
  row(os, "lambda_crit / R (approx)", theory::lambda_crit_eq27(p), "Eq. (27)");
  row(os, "k_crit R (approx)", theory::k_crit_approx(p), "Eq. (26)");
  row(os, "k_crit R, beta_swim = 0.8", theory::k_crit(p, 0.8), "Eq. (25)");
  row(os, "gamma t_R, delta_lag = 0.1", theory::growth_rate(p, k, 0.1), "Eq. (30) at k_crit");
  return os.str();
}

namespace {
// A table cell: a | inside it would end the cell.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}
// A default as the table shows it: a text key's in quotes, so that "" is seen.
std::string shown(const KeySpec& s, const std::string& value) {
  return s.type == KeyType::text ? "\"" + value + "\"" : value;
}
}  // namespace

std::string keys_markdown() {
  std::string out =
      "| table | key | symbol [unit] | meaning | default | allowed |\n"
      "|---|---|---|---|---|---|\n";
  const Params defaults;
  for (const KeySpec& s : key_specs()) {
    const std::string symbol = symbol_with_unit(s);
    const std::string value = get_text(defaults, s);
    out += "| " + std::string(s.table) + " | `" + std::string(s.name) + "` | " +
           (symbol.empty() ? "–" : symbol) + " | " + cell(meaning_with_equation(s)) + " | " +
           (s.type == KeyType::choice || s.type == KeyType::text ? "`" + shown(s, value) + "`"
                                                                 : value) +
           " | " + cell(describe_range(s)) + (s.needs_reset ? "; fixes the start" : "") + " |\n";
  }
  return out;
}

int info_command(const InfoOptions& o) {
  if (o.schema) {
    std::printf("%s\n", io::config_schema().dump(2).c_str());
    return 0;
  }
  if (o.markdown) {
    std::fputs(keys_markdown().c_str(), stdout);
    return 0;
  }
  const Params p = resolve_params(o.config);
  if (o.json) {
    const nlohmann::json j = {{"params", io::params_json(p)},
                              {"keys", io::keys_json()},
                              {"derived", io::derived_json(p)},
                              {"constraints", io::constraints_json(p)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::fputs(info_text(p).c_str(), stdout);
  }
  return 0;
}

}  // namespace boidloop::cli
