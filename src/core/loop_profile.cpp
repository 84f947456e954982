#include "core/loop_profile.hpp"

#include <cmath>

#include "core/number_text.hpp"

namespace boidloop {

namespace {

std::optional<std::string> check_list(const std::string& key, const std::string& text,
                                      const std::vector<double>& factors, int n_nodes,
                                      bool zero_allowed) {
  if (text.empty() != factors.empty())
    return key + (text.empty() ? " is uniform (\"\") but factors were given"
                               : " is set but its factors were not evaluated "
                                 "(io/loop_profile.hpp evaluates them)");
  if (factors.empty()) return std::nullopt;
  if (factors.size() != static_cast<std::size_t>(n_nodes))
    return key + ": " + std::to_string(factors.size()) +
           " factors for n_nodes = " + std::to_string(n_nodes);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const double f = factors[i];
    if (std::isfinite(f) && (zero_allowed ? f >= 0 : f > 0)) continue;
    return key + ": factor " + std::to_string(i) + " is " + shortest_text(f) + ": must be " +
           (zero_allowed ? ">= 0" : "> 0") + " and finite";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_profile(const Params& p, const LoopProfile& f) {
  if (auto e = check_list("alpha_bend_profile", p.alpha_bend_profile, f.bend, p.n_nodes, true))
    return e;
  if (auto e = check_list("mass_profile", p.mass_profile, f.mass, p.n_nodes, false)) return e;
  return check_list("k_spring_profile", p.k_spring_profile, f.spring, p.n_nodes, false);
}

}  // namespace boidloop
