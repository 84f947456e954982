#pragma once
// "Did you mean" for a command line the parser refused: an unknown command (`boidloop rn`) or an
// unknown option of a command (`run --tmax 5`), answered with the nearest name.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace boidloop::cli {

/// Every flag of `cmd`: "--name" for each long name, "-n" for each short one.
std::vector<std::string> option_flags(const CLI::App& cmd);

/// The lines to print after the parser's own message (each ending in a newline), or "" when the
/// command line names no unknown command or option with a near neighbour. `args` are the
/// arguments after the program's name.
std::string command_line_hint(CLI::App& app, const std::vector<std::string>& args);

}  // namespace boidloop::cli
