// boidloop: self-propelled particles in a flexible loop (Quillen, Smucker, Peshkov, PRE 101,
// 052618, 2020).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/analyze_command.hpp"
#include "cli/command_line_hint.hpp"
#include "cli/exit_status.hpp"
#include "cli/help_export.hpp"
#include "cli/info_command.hpp"
#include "cli/paper_command.hpp"
#include "cli/render_command.hpp"
#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"
#include "cli/view_command.hpp"
#include "sweep/comm.hpp"

int main(int argc, char** argv) {
  using namespace boidloop::cli;
  CLI::App app{
      "boidloop " BOIDLOOP_VERSION
      ": aligning, repelling self-propelled particles (boids) inside a damped elastic loop,\n"
      "the model of Quillen, Smucker & Peshkov, Phys. Rev. E 101, 052618 (2020).\n"
      "Units: R = v0 = M_boids = 1. Start with `boidloop run` (Table I, 50 t_R) or `boidloop "
      "info`.",
      "boidloop"};
  app.set_version_flag("--version", BOIDLOOP_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success, 1 the simulation failed (non-finite), 2 bad input (a config, an\n"
      "argument, a file's content), 3 the environment failed (I/O, a missing tool, memory).\n"
      "Run `boidloop COMMAND --help` for a command's options.");

  RunOptions run;
  InfoOptions info;
  AnalyzeOptions analyze;
  RenderOptions render;
  SweepCommandOptions sweep;
  PaperOptions paper;
  ViewOptions view;
  CLI::App* run_cmd = add_run_command(app, run);
  CLI::App* info_cmd = add_info_command(app, info);
  CLI::App* analyze_cmd = add_analyze_command(app, analyze);
  CLI::App* render_cmd = add_render_command(app, render);
  CLI::App* sweep_cmd = add_sweep_command(app, sweep);
  CLI::App* paper_cmd = add_paper_command(app, paper);
  CLI::App* view_cmd = add_view_command(app, view);

  // The build writes the man page and the completion script from the same help text.
  if (argc == 2 &&
      (std::string(argv[1]) == "--man-page" || std::string(argv[1]) == "--bash-completion")) {
    const bool man = std::string(argv[1]) == "--man-page";
    std::fputs((man ? man_page(app) : bash_completion(app)).c_str(), stdout);
    return code(ExitStatus::success);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (app.exit(e) == 0) return code(ExitStatus::success);
    std::fputs(command_line_hint(app, std::vector<std::string>(argv + 1, argv + argc)).c_str(),
               stderr);
    return code(ExitStatus::bad_input);
  }
  try {
    if (run_cmd->parsed()) return run_command(run);
    if (info_cmd->parsed()) return info_command(info);
    if (analyze_cmd->parsed()) return analyze_command(analyze);
    if (render_cmd->parsed()) return render_command(render);
    if (sweep_cmd->parsed()) return sweep_command(sweep);
    if (paper_cmd->parsed()) return paper_command(paper);
    if (view_cmd->parsed()) return view_command(view);
  } catch (const std::exception& e) {
    // Under mpirun every rank reads the same input: one message is enough.
    if (boidloop::sweep::world_rank_from_environment() == 0)
      std::fprintf(stderr, "boidloop: error: %s\n", e.what());
    return code(exit_status_of(e));
  }
  return code(ExitStatus::success);
}
