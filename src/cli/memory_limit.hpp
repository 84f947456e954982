#pragma once
// The memory a command may use: --memory-limit SIZE, or what this machine (and the control group
// the process runs in) has available; and the refusal of a run whose estimate is above it.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/params.hpp"

namespace boidloop::cli {

/// "8G", "500M", "1.5GiB", "123456789" (bytes) as bytes; nothing when it is none of these.
std::optional<double> parse_size(const std::string& text);

/// Available memory in bytes: MemAvailable of /proc/meminfo, lowered to the room left under the
/// control group's memory.max; nothing when neither can be read.
std::optional<double> available_memory();

/// Registers --memory-limit SIZE on `cmd`.
void add_memory_limit_option(CLI::App& cmd, std::string& limit);

/// Throws InputError when `runs_at_once` runs of `p` are estimated to need more than the limit
/// (`limit` text, or the available memory when empty), naming the estimate, the keys that drive
/// it and what to change. Does nothing when no limit is known.
void check_memory(const Params& p, int runs_at_once, const std::string& limit);

}  // namespace boidloop::cli
