#pragma once
// Config files: TOML with [model], [run] and [analysis] tables whose keys are those of key_specs().
// Every error names the file and line, the key, the value as read and the allowed range.

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/errors.hpp"
#include "core/params.hpp"

namespace boidloop::io {

/// A config file or --set override that cannot be used; what() is the whole message.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// Reads a TOML file (tables [model], [run] and [analysis]; keys as in key_specs()) into Params
/// starting from the defaults, then checks the cross-key rules of validate(). Throws ConfigError.
Params load_config(const std::string& path);

/// Same from text; `source` names the file in messages.
Params parse_config(std::string_view text, const std::string& source);

/// Applies one --set override "key=value"; the key may also be written "model.key", "run.key" or
/// "analysis.key". The value is parsed as a TOML value (0.1, 400, "still", true, ...); choice keys
/// also accept a bare word (still). Checks the key's own range but not the cross-key rules, so that
/// several overrides can be applied in turn: call validate() after the last one. Throws
/// ConfigError.
void apply_override(Params& p, std::string_view assignment);

/// The key closest to `name` by edit distance (ignoring case; a swap of neighbouring characters
/// counts as one edit), or "" when no key is within distance 3. Ties go to the earlier key.
std::string suggest_key(std::string_view name);

}  // namespace boidloop::io
