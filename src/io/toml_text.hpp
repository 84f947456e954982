#pragma once
// TOML values as text, as config files and error messages show them.

#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace boidloop::io {

/// A real: the shortest spelling that reads back as the same double, always with a fraction or
/// an exponent, so that TOML reads it back as a float ("0.2", "1e-05", "20.0").
std::string show_real(double v);

/// Any TOML value on one line, as it would be written ("{...}" for a table).
std::string show_value(const toml::node& n);

}  // namespace boidloop::io
