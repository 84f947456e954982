#pragma once
// The config file of a Params: TOML text with the [model], [run] and [analysis] tables, written
// from the key table alone, so that `boidloop run` (config.toml, checkpoints) and the viewer's
// export write the same text. No parser here: reading TOML is io/config's job.

#include <string>
#include <string_view>

#include "core/params.hpp"

namespace boidloop {

/// Every key of `p`, one line each in table order, with a trailing comment giving the paper
/// symbol, the unit and the meaning. Reals are written as the shortest text that reads back as
/// the same double (always with a fraction or an exponent) and integers as integers, so that
/// io::parse_config(params_toml(p), ...) == p exactly.
std::string params_toml(const Params& p);

/// A real as a TOML float: the shortest round-trip text, with ".0" when it would read as an
/// integer ("0.2", "1e-05", "20.0", "inf").
std::string toml_real(double v);

/// `text` as a TOML basic string: in double quotes, `"` and `\` escaped, a control character as
/// \u00XX. Every surface that shows a text value (TOML, messages, --json) spells it this way.
std::string toml_string(std::string_view text);

}  // namespace boidloop
