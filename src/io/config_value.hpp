#pragma once
// One TOML value into one key: the conversion that config files, --set and the [base.*] tables of
// sweep files share, so that each accepts and refuses the same values with the same message.

#include <optional>
#include <string>

#include <toml++/toml.h>

#include "core/params.hpp"

namespace boidloop::io {

/// Sets the key of `spec` from a TOML value (an integer for integer keys, a number for real ones,
/// a string for choices). On failure returns "key = value: reason" (the value as written), and
/// leaves `p` unchanged.
std::optional<std::string> assign_value(Params& p, const KeySpec& spec, const toml::node& node);

}  // namespace boidloop::io
