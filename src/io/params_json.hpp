#pragma once
// The key table as JSON: each key's value (summary.json, `info --json`), its description (`info
// --json`'s "keys") and a JSON Schema of a config file (`info --schema`, for editors), all read
// from core's key_specs().

#include <nlohmann/json.hpp>

#include "core/params.hpp"

namespace boidloop::io {

/// The key's value as JSON: an integer, a number or the choice's spelling.
nlohmann::json key_value_json(const Params& p, const KeySpec& spec);

/// Every parameter under its config key, in table order.
nlohmann::json params_json(const Params& p);

/// Every key with its table, symbol, unit, meaning, equation, type, range (bounds and text),
/// choices, default and whether it fixes the start.
nlohmann::json keys_json();

/// A JSON Schema (draft 2020-12) of a config file: the tables as objects of their keys, each key
/// with its type, bounds, choices, default and description; unknown keys and tables refused.
/// The cross-key rules of validate() (inner_radius < init_radius, t_max/dt) are beyond it.
nlohmann::json config_schema();

}  // namespace boidloop::io
