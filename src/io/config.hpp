#pragma once
// Config files: TOML with a [model] and a [run] table whose keys are those of key_specs(). Every
// error names the file and line, the key, the value as read and the allowed range.

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/params.hpp"

namespace boidloop::io {

/// A config file or --set override that cannot be used; what() is the whole message.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a TOML file (tables [model] and [run]; keys as in key_specs()) into Params starting from
/// the defaults, then checks the cross-key rules of validate(). Throws ConfigError.
Params load_config(const std::string& path);

/// Same from text; `source` names the file in messages.
Params parse_config(std::string_view text, const std::string& source);

/// Applies one --set override "key=value"; the key may also be written "model.key" or "run.key".
/// The value is parsed as a TOML value (0.1, 400, "still", true, ...); choice keys also accept a
/// bare word (still). Checks the key's own range but not the cross-key rules, so that several
/// overrides can be applied in turn: call validate() after the last one. Throws ConfigError.
void apply_override(Params& p, std::string_view assignment);

/// Every key of `p` as TOML text with [model] and [run] tables, one line per key with a trailing
/// comment giving the paper symbol and meaning. Reals are written with 17 significant digits and
/// integers as integers, so that parse_config(to_toml(p), ...) == p exactly.
std::string to_toml(const Params& p);

/// The key closest to `name` by edit distance (ignoring case; a swap of neighbouring characters
/// counts as one edit), or "" when no key is within distance 3. Ties go to the earlier key.
std::string suggest_key(std::string_view name);

}  // namespace boidloop::io
