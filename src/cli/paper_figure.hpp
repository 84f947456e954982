#pragma once
// What every figure of `boidloop paper` is made with: where to write, how much to run, and the
// tools. Each figure writes DIR/figN/ (its data tables first, then figN.png) and runs what it
// needs into DIR/runs/<preset>/ (DIR/runs-quick/ with --quick), where finished runs are kept and
// reused.

#include <filesystem>

#include "cli/paper_tools.hpp"

namespace boidloop::cli {

struct PaperContext {
  PaperTools tools;
  std::filesystem::path out;  // DIR
  bool quick = false;         // the reduced presets of configs/paper/quick/
  int jobs = 1;               // runs at a time
  bool quiet = false;
  std::filesystem::path figure_dir(const char* fig) const { return out / fig; }
  /// DIR/runs/, or DIR/runs-quick/ with --quick: a quick preset has the name of its full one
  /// but other points, and a sweep directory resumes only the sweep that made it.
  std::filesystem::path runs_dir() const { return out / (quick ? "runs-quick" : "runs"); }
  /// The preset `name` (e.g. "fig1a"): configs/paper/quick/NAME.toml with --quick, else
  /// configs/paper/NAME.toml.
  std::filesystem::path preset(const std::string& name) const {
    return (quick ? tools.presets() / "quick" : tools.presets()) / (name + ".toml");
  }
};

}  // namespace boidloop::cli
