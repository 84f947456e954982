#include "cli/render_snapshot.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "cli/render_input.hpp"
#include "cli/render_output.hpp"
#include "io/file_name.hpp"
#include "io/run_files.hpp"
#include "render/snapshot.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

namespace {
constexpr int kSnapshotSize = 800;
}  // namespace

int render_snapshot(const RenderOptions& o) {
  if (o.inputs.size() != 1)
    throw std::invalid_argument("render: give one INPUT for a snapshot (got " +
                                std::to_string(o.inputs.size()) + "); several need --montage");
  const RenderInput src = find_render_input(o.inputs[0]);
  fs::path out = o.out;
  if (!out.empty()) {
    const std::string ext = io::lower_extension(out);
    if (ext != ".png" && ext != ".svg")
      throw std::invalid_argument("--out " + o.out + ": unknown extension '" + ext +
                                  "'; use .png or .svg");
  }
  const Picture pic = read_picture(src, o.frame);
  if (out.empty()) {
    out = src.gsd ? src.file.parent_path() / io::RunFiles::frame_png(pic.frame)
                  : src.file.parent_path() / (src.file.stem().string() + ".png");
  }
  render::SnapshotStyle style = snapshot_style(o, kSnapshotSize);
  style.label = picture_label(o, pic.time);
  make_parent_directory(out);
  if (io::lower_extension(out) == ".svg")
    render::write_svg(pic.state, style, out.string());
  else
    render::write_png(pic.state, style, out.string());
  say(o, "wrote " + out.string());
  return 0;
}

}  // namespace boidloop::cli
