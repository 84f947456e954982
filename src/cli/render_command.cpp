#include "cli/render_command.hpp"

#include "cli/render_montage.hpp"
#include "cli/render_movie.hpp"
#include "cli/render_snapshot.hpp"

namespace boidloop::cli {

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Draw pictures in the style of the paper's Fig. 1 (navy boids, red nodes): a snapshot of "
      "one frame as PNG or SVG, a montage of several runs in rows with a title per row and a "
      "value per panel (--montage), or an H.264 movie of a trajectory through ffmpeg (--movie).");
  cmd->add_option("inputs", o.inputs,
                  "a run directory (its trajectory.gsd, else its final_state.csv), a trajectory "
                  "FILE.gsd[:FRAME] or a state CSV; several for --montage")
      ->type_name("INPUT");
  cmd->add_option("--frame", o.frame,
                  "trajectory frame to draw, from 0; negative counts from the end (default -1, "
                  "the last)")
      ->type_name("K");
  CLI::Option* out = cmd->add_option(
      "--out,-o", o.out,
      "the snapshot's file, .png or .svg (default: frame_K.png beside the trajectory, or "
      "NAME.png beside NAME.csv)");
  cmd->add_option("--size", o.size,
                  "pixels: the snapshot's width and height (default 800), a montage panel's "
                  "(default 240) or a movie's (even; default 720)")
      ->check(CLI::Range(16, 8192))
      ->type_name("PX");
  cmd->add_option("--view", o.view,
                  "half the visible width in R, centred on the loop's centroid (default 1.3)")
      ->check(CLI::Range(1e-6, 1e6))
      ->type_name("HALF_WIDTH");
  cmd->add_flag("--springs", o.springs, "draw the loop's springs as thin grey lines");
  CLI::Option* label =
      cmd->add_option("--label", o.label,
                      "text in the top-left corner instead of the time (\"t = 12.5 t_R\")")
          ->type_name("TEXT");
  CLI::Option* no_label = cmd->add_flag("--no-label", o.no_label, "no text in the picture");
  label->excludes(no_label);

  CLI::Option* montage = cmd->add_option(
      "--montage", o.montage,
      "write a montage of the INPUTs to OUT (.png or .svg): one row per --row, or the INPUTs in "
      "rows of --columns panels");
  montage->type_name("OUT")->excludes(out)->excludes(label);
  CLI::Option* rows = cmd->add_option(
      "--row", o.rows,
      "one montage row: its title, then its INPUTs left to right (repeat for more rows); a title "
      "that is a parameter (e.g. alpha_bend) is also the value each panel shows");
  rows->expected(2, CLI::detail::expected_max_vector_size)
      ->type_name("TITLE INPUT...")
      ->needs(montage);
  cmd->add_option("--columns", o.columns, "montage panels per row (default: all in one row)")
      ->check(CLI::Range(1, 10000))
      ->type_name("N")
      ->needs(montage)
      ->excludes(rows);
  cmd->add_option("--value-key", o.value_key,
                  "the parameter each montage panel shows, read from the run's summary.json "
                  "(or config.toml), e.g. d_align (default: the --row title when it is a "
                  "parameter, else the run's name)")
      ->type_name("KEY")
      ->needs(montage);
  cmd->add_option("--title", o.title,
                  "the montage's row title when the INPUTs are given without --row (default: "
                  "the --value-key)")
      ->type_name("TEXT")
      ->needs(montage)
      ->excludes(rows);
  cmd->add_flag("--sort", o.sort,
                "order each montage row by the increasing value it shows (--value-key, or the "
                "--row title when that is a parameter)")
      ->needs(montage);

  CLI::Option* movie = cmd->add_option(
      "--movie", o.movie,
      "write a movie of the trajectory to OUT (.mp4, .mov or .mkv; H.264 through ffmpeg)");
  movie->type_name("OUT")->excludes(out)->excludes(montage)->excludes("--frame");
  cmd->add_option("--fps", o.fps, "movie frames per second (default 25)")
      ->check(CLI::Range(0.01, 1000.0))
      ->type_name("N")
      ->needs(movie);
  cmd->add_option("--every", o.every, "use every K-th trajectory frame, from the first (default 1)")
      ->check(CLI::Range(1, 1000000000))
      ->type_name("K")
      ->needs(movie);
  cmd->add_option("--ffmpeg", o.ffmpeg, "the ffmpeg to run (default: ffmpeg from PATH)")
      ->type_name("PATH")
      ->needs(movie);
  cmd->add_flag("--quiet,-q", o.quiet, "no progress bar and no messages");
  cmd->footer(
      "Examples:\n"
      "  boidloop render runs/bullet                      the last frame -> "
      "runs/bullet/frame_K.png\n"
      "  boidloop render runs/bullet --frame 20 --out f20.svg --springs\n"
      "  boidloop render runs/bullet/trajectory.gsd:-2 --size 400 --view 1.6 --no-label\n"
      "  boidloop render runs/bullet/final_state.csv --out final.png --label \"d_align = 1.1\"\n"
      "  boidloop render --montage d_align.png --value-key d_align --sort runs/d_align_*\n"
      "  boidloop render --montage fig1.png --value-key alpha_bend --columns 11 runs/bend_*\n"
      "  boidloop render --montage fig1.png --sort \\\n"
      "      --row alpha_bend runs/bend_* --row d_align runs/align_* --row mass_ratio runs/mass_*\n"
      "  boidloop render --movie bullet.mp4 --fps 30 --every 2 runs/bullet\n"
      "Montage panels show the run's last frame (or --frame K of each). Exit status: 0 done, "
      "1 ffmpeg is missing or failed, 2 bad input.");
  return cmd;
}

int render_command(const RenderOptions& o) {
  if (!o.montage.empty()) return render_montage(o);
  if (!o.movie.empty()) return render_movie(o);
  return render_snapshot(o);
}

}  // namespace boidloop::cli
