#pragma once
// `boidloop paper fig1|fig2|fig3|fig4|all`: runs what a figure of the paper needs (the presets of
// configs/paper/, reusing finished runs) and draws it as PNG, beside the data it plots.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace boidloop::cli {

struct PaperOptions {
  std::string figure;      // fig1, fig2, fig3, fig4 or all
  std::string out;         // DIR
  bool quick = false;      // the reduced presets of configs/paper/quick/
  int jobs = 0;            // runs at a time; 0: one per core
  std::string source_dir;  // holds configs/paper/ and scripts/paper/; "" = the built-in one
  bool quiet = false;
};

/// Registers the subcommand; `o` must outlive parsing.
CLI::App* add_paper_command(CLI::App& app, PaperOptions& o);

/// The figures that `figure` names, in order: {"fig1"} .. or all four for "all".
std::vector<std::string> paper_figures(const std::string& figure);

/// Runs it; returns the exit code (0 done, 1 a run, a tool or a plot failed, 2 bad input). Bad
/// input throws (main prints it and exits 2).
int paper_command(const PaperOptions& o);

}  // namespace boidloop::cli
