#pragma once
// The options every command that takes a config shares: CONFIG, --set key=value, --seed.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace boidloop::cli {

struct ConfigOptions {
  std::string config;               // a TOML file, or "" for the defaults
  std::vector<std::string> sets;    // key=value, applied in order after the file
  std::optional<std::string> seed;  // checked in resolve_params
};

void add_config_options(CLI::App& app, ConfigOptions& o);

/// Defaults, then the file, then each --set, then --seed. Throws io::ConfigError.
Params resolve_params(const ConfigOptions& o);

}  // namespace boidloop::cli
