#include "cli/render_movie.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "cli/exit_status.hpp"
#include "cli/progress.hpp"
#include "cli/render_input.hpp"
#include "cli/render_output.hpp"
#include "io/file_name.hpp"
#include "io/gsd.hpp"
#include "render/movie.hpp"

namespace boidloop::cli {

namespace {
constexpr int kMovieSize = 720;
}  // namespace

int render_movie(const RenderOptions& o) {
  if (o.inputs.size() != 1)
    throw std::invalid_argument("--movie " + o.movie + ": give one INPUT (a run directory or a " +
                                "trajectory), got " + std::to_string(o.inputs.size()));
  if (!render::is_movie_extension(o.movie))
    throw std::invalid_argument("--movie " + o.movie + ": unknown extension '" +
                                io::lower_extension(o.movie) + "'; use .mp4, .mov or .mkv");
  const int size = o.size.value_or(kMovieSize);
  if (size % 2 != 0)
    throw std::invalid_argument("--size " + std::to_string(size) +
                                ": a movie needs an even size (yuv420p)");
  const RenderInput src = find_render_input(o.inputs[0]);
  if (!src.gsd)
    throw std::invalid_argument(o.inputs[0] + ": a movie needs a trajectory (trajectory.gsd)");
  if (src.spec_frame)
    throw std::invalid_argument(o.inputs[0] + ": a movie uses every frame; leave out \":K\"");
  const io::GsdReader reader(src.file.string());
  reader.check_complete();  // a movie of a cut trajectory would end early
  const std::int64_t n = reader.n_frames();
  if (n == 0) throw std::invalid_argument(o.inputs[0] + ": the trajectory is empty");
  const std::int64_t total = (n - 1) / o.every + 1;

  render::SnapshotStyle style = snapshot_style(o, kMovieSize);
  render::MovieOptions options;
  options.fps = o.fps;
  options.ffmpeg = o.ffmpeg;
  make_parent_directory(o.movie);
  try {
    render::MovieWriter writer(o.movie, size, size, options);
    ProgressBar bar(total, "frames", !o.quiet);
    std::int64_t done = 0;
    for (std::int64_t k = 0; k < n; k += o.every) {
      const io::GsdFrame f = reader.read_frame(k);
      style.label = picture_label(o, f.time);
      writer.add_frame(f.state, style);
      bar.update(++done);
    }
    writer.finish();
    bar.finish(done);
  } catch (const render::MovieError& e) {
    std::fprintf(stderr, "boidloop: error: %s\n", e.what());
    return code(ExitStatus::environment);
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", o.fps);
  say(o, "wrote " + o.movie + " (" + std::to_string(total) + " frames at " + rate + " fps, " +
             std::to_string(size) + "x" + std::to_string(size) + " px)");
  return 0;
}

}  // namespace boidloop::cli
