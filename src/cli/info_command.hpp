#pragma once
// `boidloop info`: every key, derived quantity and constraint verdict of a config, and the linear
// theory of Sec. III C.

#include <CLI/CLI.hpp>

#include "cli/config_options.hpp"

namespace boidloop::cli {

struct InfoOptions {
  ConfigOptions config;
  bool json = false;
  bool schema = false;    // a JSON Schema of a config file instead of the report
  bool markdown = false;  // the table of keys as Markdown (README's "Configuration keys")
};

CLI::App* add_info_command(CLI::App& app, InfoOptions& o);

/// The report as text.
std::string info_text(const Params& p);

/// Every key as a row of a Markdown table: table, key, symbol [unit], meaning, default, allowed.
std::string keys_markdown();

int info_command(const InfoOptions& o);

}  // namespace boidloop::cli
