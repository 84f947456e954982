#pragma once
// The help text of the commands as a man page and as a bash completion script, both written from
// the same CLI11 description that `--help` prints, so that they cannot disagree with it. The build
// writes them (`boidloop --man-page`, `--bash-completion`) and `cmake --install` installs them.

#include <CLI/CLI.hpp>
#include <string>

namespace boidloop::cli {

/// boidloop(1) in roff: name, synopsis, description, each command with its options and
/// examples, and the exit statuses.
std::string man_page(CLI::App& app);

/// A bash completion function: the commands, and each command's options after it.
std::string bash_completion(CLI::App& app);

}  // namespace boidloop::cli
