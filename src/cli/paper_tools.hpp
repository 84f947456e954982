#pragma once
// What `boidloop paper` needs outside itself: the preset sweep files (configs/paper/), the
// plotting scripts (scripts/paper/) and Debian's python3 with matplotlib, which draws the plots.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace boidloop::cli {

/// A figure that cannot be made (missing tool, failed plot); what() is the whole message.
class PaperError : public EnvironmentError {
 public:
  using EnvironmentError::EnvironmentError;
};

struct PaperTools {
  std::filesystem::path source_dir;  // holds configs/paper/ and scripts/paper/
  std::string python;                // the interpreter that runs the plotting scripts
  std::filesystem::path presets() const { return source_dir / "configs" / "paper"; }
  std::filesystem::path scripts() const { return source_dir / "scripts" / "paper"; }
};

/// The tools: source_dir from `source_override`, else $BOIDLOOP_SOURCE_DIR, else the source tree
/// this binary was built from; python from $BOIDLOOP_PYTHON, else /usr/bin/python3 (Debian's,
/// with matplotlib; the python3 first on PATH may lack it). Checks nothing.
PaperTools find_paper_tools(const std::string& source_override);

/// Throws PaperError naming what is missing: the presets, the scripts, python, or matplotlib
/// (with the Debian package that provides it).
void check_paper_tools(const PaperTools& tools);

/// Runs `python scripts/paper/SCRIPT ARGS...` (no shell) and throws PaperError naming the
/// script and its exit status unless it exits 0.
void run_plot_script(const PaperTools& tools, const std::string& script,
                     const std::vector<std::string>& args);

}  // namespace boidloop::cli
