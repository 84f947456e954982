#include "cli/paper_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "cli/exit_status.hpp"
#include "cli/paper_fig1.hpp"
#include "cli/paper_fig2.hpp"
#include "cli/paper_fig3.hpp"
#include "cli/paper_fig4.hpp"
#include "cli/paper_locomotion.hpp"
#include "cli/paper_noise.hpp"
#include "cli/paper_scaling.hpp"
#include "cli/paper_soft_quarter.hpp"
#include "cli/paper_theory.hpp"
#include "cli/progress.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

CLI::App* add_paper_command(CLI::App& app, PaperOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "paper",
      "Reproduce a figure of the paper: run the simulations it needs (the sweep presets in "
      "configs/paper/, Table II), then draw it as PNG beside the data it plots. fig1: the "
      "5 x 11 montage of the Table II series; fig2: the steady-state diagrams (a)-(c); fig3: the "
      "phase velocities of Eq. (24) (theory, no runs); fig4: the growth of the boundary modes "
      "with fitted rates and the delta_lag of Eq. (31); scaling: the transition lines of Fig. 2 "
      "against N_boids and the mass ratio, fitted as power laws; theory: Sec. III C measured mode "
      "by "
      "mode (wave speeds, tension, the swim pressure's beta and delta, growth against the "
      "discrete loop's solver; not part of all); soft_quarter: a loop soft on one quarter beside "
      "the "
      "uniform one, the corrugation along the loop over time (docs/studies/soft_quarter.md); "
      "locomotion: the loop as a swimmer, the centroid's MSD for circulating, bullet and noisy "
      "flocks (docs/studies/locomotion.md); noise: the state diagram over rotational noise by "
      "d_align at two densities (docs/studies/noise.md); none of the four is part of all. "
      "Finished runs in DIR/runs/ are reused, so an interrupted call continues where it "
      "stopped.");
  cmd->add_option(
         "figure", o.figure,
         "fig1, fig2, fig3, fig4, scaling, all five, theory, soft_quarter, locomotion or noise")
      ->required()
      ->check(CLI::IsMember({"fig1", "fig2", "fig3", "fig4", "scaling", "all", "theory",
                             "soft_quarter", "locomotion", "noise"}))
      ->type_name("FIGURE");
  cmd->add_option("--out,-o", o.out,
                  "output directory: DIR/figN/ gets figN.png and its CSV tables, DIR/runs/ the "
                  "run directories (one per preset)")
      ->required()
      ->type_name("DIR");
  cmd->add_flag("--quick", o.quick,
                "the reduced presets of configs/paper/quick/ (40 runs of 30 t_R, into "
                "DIR/runs-quick/): every finding in about a minute, for CI");
  cmd->add_option("--jobs,-j", o.jobs, "runs at a time, one thread each (default: one per core)")
      ->check(CLI::Range(1, 4096))
      ->type_name("N");
  cmd->add_option("--source-dir", o.source_dir,
                  "the boidloop source tree, which holds configs/paper/ and scripts/paper/ "
                  "(default: $BOIDLOOP_SOURCE_DIR, else the tree this binary was built from)")
      ->type_name("DIR");
  cmd->add_flag("--quiet,-q", o.quiet, "no progress and no messages");
  cmd->footer(
      "Examples:\n"
      "  boidloop paper fig3 --out paper                  theory only: paper/fig3/fig3.png\n"
      "  boidloop paper all --out paper --jobs 2          every figure and the scalings\n"
      "  boidloop paper all --out /tmp/p --quick          the CI version\n"
      "  boidloop paper theory --out paper --jobs 2       Sec. III C mode by mode (40 runs)\n"
      "  boidloop paper soft_quarter --out paper          a loop soft on one quarter (8 runs)\n"
      "  boidloop paper locomotion --out paper --jobs 2   the loop as a swimmer (12 runs)\n"
      "  boidloop paper noise --out paper --jobs 2        noise against alignment (414 runs)\n"
      "Plots are drawn by scripts/paper/plot_figN.py with Debian's /usr/bin/python3 and "
      "matplotlib ($BOIDLOOP_PYTHON names another python). docs/reproduction.md compares every "
      "figure with the paper. Exit status: 0 done, 1 a run, python or a plot failed, 2 bad "
      "input.");
  return cmd;
}

std::vector<std::string> paper_figures(const std::string& figure) {
  const std::vector<std::string> all{"fig1", "fig2", "fig3", "fig4", "scaling"};
  if (figure == "all") return all;
  if (figure == "theory" || figure == "soft_quarter" || figure == "locomotion" ||
      figure == "noise" || std::find(all.begin(), all.end(), figure) != all.end())
    return {figure};
  throw std::invalid_argument(
      "paper: unknown figure '" + figure +
      "'; use fig1, fig2, fig3, fig4, scaling, all, theory, soft_quarter, locomotion or noise");
}

namespace {

void make_figure(const std::string& fig, const PaperContext& ctx) {
  if (fig == "fig1") return make_fig1(ctx);
  if (fig == "fig2") return make_fig2(ctx);
  if (fig == "fig3") return make_fig3(ctx);
  if (fig == "theory") return make_theory(ctx);
  if (fig == "soft_quarter") return make_soft_quarter(ctx);
  if (fig == "locomotion") return make_locomotion(ctx);
  if (fig == "noise") return make_noise(ctx);
  if (fig == "scaling") return make_scaling(ctx);
  make_fig4(ctx);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int paper_command(const PaperOptions& o) {
  const std::vector<std::string> figures = paper_figures(o.figure);
  PaperContext ctx;
  ctx.tools = find_paper_tools(o.source_dir);
  ctx.out = o.out;
  ctx.quick = o.quick;
  ctx.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ctx.quiet = o.quiet;
  try {
    check_paper_tools(ctx.tools);
  } catch (const PaperError& e) {
    std::fprintf(stderr, "boidloop: paper: %s\n", e.what());
    return code(ExitStatus::environment);
  }
  std::error_code ec;
  fs::create_directories(ctx.out, ec);
  if (ec) throw EnvironmentError("--out " + o.out + ": cannot create it: " + ec.message());
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const auto fig_start = std::chrono::steady_clock::now();
    if (!o.quiet)
      std::fprintf(stderr, "boidloop: paper: %s (%zu of %zu)%s\n", figures[i].c_str(), i + 1,
                   figures.size(), o.quick ? ", quick" : "");
    try {
      make_figure(figures[i], ctx);
    } catch (const PaperError& e) {
      std::fprintf(stderr, "boidloop: paper: %s: %s\n", figures[i].c_str(), e.what());
      return code(ExitStatus::environment);
    }
    if (!o.quiet)
      std::fprintf(stderr, "boidloop: paper: wrote %s in %s\n",
                   (ctx.figure_dir(figures[i].c_str()) / (figures[i] + ".png")).string().c_str(),
                   format_duration(seconds_since(fig_start)).c_str());
  }
  if (!o.quiet && figures.size() > 1)
    std::fprintf(stderr, "boidloop: paper: %zu figures in %s\n", figures.size(),
                 format_duration(seconds_since(start)).c_str());
  return 0;
}

}  // namespace boidloop::cli
