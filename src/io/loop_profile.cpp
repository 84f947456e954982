#include "io/loop_profile.hpp"

#include <cmath>
#include <numbers>

#include "core/number_text.hpp"
#include "io/config.hpp"
#include "io/expression.hpp"

namespace boidloop::io {

namespace {

// What each key allows, and where along the loop its entry i sits.
struct ProfileKey {
  const char* name;
  bool zero_allowed;  // a node without bending stiffness is allowed; a massless node is not
  double offset;      // s_i = (i + offset) / N_nodes
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const ProfileKey& key, const std::string& text, const std::string& why) {
  std::string msg = key.name;
  msg += " = \"";
  msg += clip_text(text);
  msg += "\": ";
  msg += why;
  throw ConfigError(msg);
}

std::vector<double> from_list(const ProfileKey& key, const std::string& text, int n_nodes) {
  std::vector<double> out;
  std::string_view rest = text;
  for (;;) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    double v = 0;
    if (item.empty() || read_number(item, v) != item.size())
      fail(key, text,
           "entry " + std::to_string(out.size()) + " '" + clip_text(item) + "' is not a number");
    out.push_back(v);
    if (out.size() > static_cast<std::size_t>(n_nodes)) break;
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  if (out.size() != static_cast<std::size_t>(n_nodes))
    fail(key, text,
         (out.size() > static_cast<std::size_t>(n_nodes) ? "more than " : "") +
             std::to_string(out.size()) + " factors for n_nodes = " + std::to_string(n_nodes) +
             "; a list gives one per node");
  return out;
}

std::vector<double> from_expression(const ProfileKey& key, const std::string& text, int n_nodes) {
  Expression e;
  try {
    e = Expression::parse(text);
  } catch (const ExpressionError& err) {
    fail(key, text, err.what());
  }
  for (const std::string& name : e.names())
    if (name != "s" && name != "pi")
      fail(key, text, "unknown name '" + clip_text(name) + "'; a profile knows s and pi");
  std::vector<double> out(static_cast<std::size_t>(n_nodes));
  for (int i = 0; i < n_nodes; ++i) {
    const double s = (i + key.offset) / n_nodes;
    out[i] = e.evaluate([s](std::string_view name) { return name == "s" ? s : std::numbers::pi; });
  }
  return out;
}

std::vector<double> factors(const ProfileKey& key, const std::string& text, int n_nodes) {
  if (text.empty()) return {};
  std::vector<double> f = text.find(',') != std::string::npos ? from_list(key, text, n_nodes)
                                                              : from_expression(key, text, n_nodes);
  for (int i = 0; i < n_nodes; ++i) {
    const double v = f[i];
    if (std::isfinite(v) && (key.zero_allowed ? v >= 0 : v > 0)) continue;
    fail(key, text,
         "the factor at node " + std::to_string(i) +
             " (s = " + shortest_text((i + key.offset) / n_nodes) + ") is " + shortest_text(v) +
             ": must be finite and " + (key.zero_allowed ? ">= 0" : "> 0"));
  }
  return f;
}

}  // namespace

LoopProfile loop_profile(const Params& p) {
  LoopProfile f;
  f.bend = factors({"alpha_bend_profile", true, 0.0}, p.alpha_bend_profile, p.n_nodes);
  f.mass = factors({"mass_profile", false, 0.0}, p.mass_profile, p.n_nodes);
  f.spring = factors({"k_spring_profile", false, 0.5}, p.k_spring_profile, p.n_nodes);
  return f;
}

std::string profile_list_text(const std::vector<double>& factors) {
  std::string out;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if (i > 0) out += ", ";
    out += shortest_text(factors[i]);
  }
  return out;
}

}  // namespace boidloop::io
