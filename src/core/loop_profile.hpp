#pragma once
// LoopProfile: the loop's properties as they vary along its length (docs/model.md, Extensions),
// one factor per node or per spring. Core takes the factors; the text keys alpha_bend_profile,
// mass_profile and k_spring_profile that give them are evaluated above core
// (io/loop_profile.hpp), so that core parses nothing.

#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace boidloop {

struct LoopProfile {
  std::vector<double> bend;    // factor on alpha_bend at node i; empty: uniform
  std::vector<double> mass;    // factor on m_node at node i, mean 1; empty: uniform
  std::vector<double> spring;  // factor on k_s of spring i -> i+1; empty: uniform
  bool operator==(const LoopProfile&) const = default;
};

/// Why `f` cannot go with `p`, or nothing: each list empty exactly when its key is "", else of
/// N_nodes finite factors, bending >= 0, mass and springs > 0.
std::optional<std::string> check_profile(const Params& p, const LoopProfile& f);

}  // namespace boidloop
