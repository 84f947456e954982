#pragma once
// The text keys alpha_bend_profile, mass_profile and k_spring_profile, evaluated into the factors
// core takes (core/loop_profile.hpp). A value is "" (uniform), an expression in the arc fraction
// s with the constant pi (io/expression.hpp), e.g. "1 - 0.9*(s < 0.25)", or a list of one factor
// per node (per spring) separated by commas, which a TOML array of numbers becomes.

#include <string>

#include "core/loop_profile.hpp"
#include "core/params.hpp"

namespace boidloop::io {

/// The factors of the profile keys of `p`: bending and mass at s_i = i/N_nodes, springs at
/// s = (i + 1/2)/N_nodes (spring i -> i+1). Throws ConfigError naming the key, the value and
/// the node where a factor is out of range (bending >= 0, mass and springs > 0, all finite).
LoopProfile loop_profile(const Params& p);

/// A list of numbers as a profile key spells it: "1, 0.5, 2".
std::string profile_list_text(const std::vector<double>& factors);

}  // namespace boidloop::io
