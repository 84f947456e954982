#pragma once
// `boidloop info`: every key, derived quantity and constraint verdict of a config, and the linear
// theory of Sec. III C.

#include <CLI/CLI.hpp>

#include "cli/config_options.hpp"

namespace boidloop::cli {

struct InfoOptions {
  ConfigOptions config;
  bool json = false;
};

CLI::App* add_info_command(CLI::App& app, InfoOptions& o);

/// The report as text.
std::string info_text(const Params& p);

int info_command(const InfoOptions& o);

}  // namespace boidloop::cli
