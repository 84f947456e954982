#include "cli/render_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "cli/progress.hpp"
#include "core/params.hpp"
#include "io/config.hpp"
#include "io/file_name.hpp"
#include "io/gsd.hpp"
#include "io/state_csv.hpp"
#include "render/montage.hpp"
#include "render/movie.hpp"
#include "render/snapshot.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;
using io::lower_extension;

namespace {
constexpr int kSnapshotSize = 800;
constexpr int kPanelSize = 240;
constexpr int kMovieSize = 720;
}  // namespace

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

namespace {

// Where a picture comes from: a trajectory (with an optional frame from "FILE.gsd:K") or a state
// CSV, and the run directory whose summary.json and config.toml describe it.
struct Source {
  std::string arg;   // as the user wrote it
  fs::path file;     // trajectory.gsd or the CSV
  bool gsd = false;  // else CSV
  std::optional<std::int64_t> spec_frame;
  fs::path run_dir;
};

Source find_source(const std::string& arg) {
  Source s;
  s.arg = arg;
  std::error_code ec;
  if (fs::is_directory(arg, ec)) {
    s.run_dir = arg;
    if (fs::is_regular_file(s.run_dir / "trajectory.gsd", ec)) {
      s.file = s.run_dir / "trajectory.gsd";
      s.gsd = true;
    } else if (fs::is_regular_file(s.run_dir / "final_state.csv", ec)) {
      s.file = s.run_dir / "final_state.csv";
    } else {
      throw std::invalid_argument(arg +
                                  ": not a run directory (no trajectory.gsd nor final_state.csv)");
    }
    return s;
  }
  const auto [path, frame] = io::split_frame_spec(arg);
  s.file = path;
  s.run_dir = s.file.parent_path().empty() ? fs::path(".") : s.file.parent_path();
  const std::string ext = lower_extension(s.file);
  if (!fs::exists(s.file, ec)) throw std::invalid_argument(arg + ": no such file or directory");
  if (ext == ".gsd") {
    s.gsd = true;
    if (path != arg) s.spec_frame = frame;
  } else if (ext != ".csv") {
    throw std::invalid_argument(arg +
                                ": not a run directory, a trajectory (.gsd) or a state CSV (.csv)");
  }
  return s;
}

std::optional<nlohmann::json> read_summary(const fs::path& run_dir) {
  std::error_code ec;
  const fs::path p = run_dir / "summary.json";
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

// One picture: the state, its time (NaN when unknown) and the frame it came from (-1 for a CSV).
struct Picture {
  State state;
  double time = NAN;
  std::int64_t frame = -1;
};

Picture read_picture(const Source& s, std::optional<std::int64_t> frame) {
  Picture p;
  if (s.gsd) {
    if (frame && s.spec_frame)
      throw std::invalid_argument(s.arg + ": the frame is given twice (\":K\" and --frame)");
    const std::int64_t want = frame ? *frame : s.spec_frame.value_or(-1);
    const io::GsdReader reader(s.file.string());
    if (reader.n_frames() == 0) throw std::invalid_argument(s.arg + ": the trajectory is empty");
    p.frame = reader.resolve_frame(want);
    io::GsdFrame f = reader.read_frame(p.frame);
    p.state = std::move(f.state);
    p.time = f.time;
    return p;
  }
  if (frame && *frame != 0 && *frame != -1)
    throw std::invalid_argument(s.arg + ": --frame " + std::to_string(*frame) +
                                ": a state CSV holds one state (frame 0)");
  p.state = io::read_state_csv(s.file.string());
  if (s.file.filename() == "final_state.csv") {
    if (auto j = read_summary(s.run_dir); j && j->contains("t") && (*j)["t"].is_number())
      p.time = (*j)["t"].get<double>();
  }
  return p;
}

void make_parent(const fs::path& out) {
  if (out.parent_path().empty()) return;
  std::error_code ec;
  fs::create_directories(out.parent_path(), ec);
  if (ec)
    throw std::invalid_argument(out.string() + ": cannot create its directory: " + ec.message());
}

std::string label_of(const RenderOptions& o, double time) {
  if (o.no_label) return "";
  if (o.label) return *o.label;
  return time_label(time);
}

render::SnapshotStyle snapshot_style(const RenderOptions& o, int default_size) {
  render::SnapshotStyle style;
  style.width = style.height = o.size.value_or(default_size);
  style.view_half_width = o.view;
  style.springs = o.springs;
  return style;
}

void say(const RenderOptions& o, const std::string& what) {
  if (!o.quiet) std::fprintf(stderr, "boidloop: %s\n", what.c_str());
}

// --- snapshot ---------------------------------------------------------------------------------

int render_snapshot(const RenderOptions& o) {
  if (o.inputs.size() != 1)
    throw std::invalid_argument("render: give one INPUT for a snapshot (got " +
                                std::to_string(o.inputs.size()) + "); several need --montage");
  const Source src = find_source(o.inputs[0]);
  fs::path out = o.out;
  if (!out.empty()) {
    const std::string ext = lower_extension(out);
    if (ext != ".png" && ext != ".svg")
      throw std::invalid_argument("--out " + o.out + ": unknown extension '" + ext +
                                  "'; use .png or .svg");
  }
  const Picture pic = read_picture(src, o.frame);
  if (out.empty()) {
    out = src.gsd ? src.file.parent_path() / ("frame_" + std::to_string(pic.frame) + ".png")
                  : src.file.parent_path() / (src.file.stem().string() + ".png");
  }
  render::SnapshotStyle style = snapshot_style(o, kSnapshotSize);
  style.label = label_of(o, pic.time);
  make_parent(out);
  if (lower_extension(out) == ".svg")
    render::write_svg(pic.state, style, out.string());
  else
    render::write_png(pic.state, style, out.string());
  say(o, "wrote " + out.string());
  return 0;
}

// --- montage ----------------------------------------------------------------------------------

// The value of parameter `key` for the run behind `s`: a number or a word.
nlohmann::json param_value(const Source& s, const std::string& key) {
  if (auto j = read_summary(s.run_dir)) {
    const auto params = j->find("params");
    if (params != j->end() && params->is_object()) {
      const auto v = params->find(key);
      if (v != params->end() && !v->is_null()) return *v;
      const std::string near = io::suggest_key(key);
      throw std::invalid_argument(s.arg + ": --value-key '" + key + "' is not a parameter in " +
                                  (s.run_dir / "summary.json").string() +
                                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  std::error_code ec;
  const fs::path config = s.run_dir / "config.toml";
  if (!fs::is_regular_file(config, ec))
    throw std::invalid_argument(s.arg + ": --value-key " + key + ": no summary.json or " +
                                "config.toml in " + s.run_dir.string());
  const KeySpec* spec = find_key(key);
  if (!spec) {
    const std::string near = io::suggest_key(key);
    throw std::invalid_argument("--value-key '" + key + "' is not a parameter" +
                                (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  const Params p = io::load_config(config.string());
  if (spec->type == KeyType::choice) return get_text(p, key);
  if (spec->type == KeyType::integer) return static_cast<long long>(get_number(p, key));
  return get_number(p, key);
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_number_integer()) return v.dump();
  if (v.is_number()) return render::format_value(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

struct Entry {
  render::MontagePanel panel;
  nlohmann::json key_value;
};

// A panel's caption when no parameter is shown: the run directory's name, or the file's.
std::string display_name(const Source& s) {
  const std::string file = s.file.filename().string();
  if (file == "trajectory.gsd" || file == "final_state.csv") {
    const fs::path dir = fs::absolute(s.run_dir).lexically_normal();
    const fs::path name = dir.has_filename() ? dir.filename() : dir.parent_path().filename();
    if (!name.empty()) return name.string();
  }
  return s.file.stem().string();
}

// The panels of one row, each showing the value of `key` (none when empty) or the run's name.
std::vector<render::MontagePanel> montage_panels(const RenderOptions& o,
                                                 const std::vector<std::string>& args,
                                                 const std::string& key) {
  if (o.sort && key.empty())
    throw std::invalid_argument(
        "--sort: give --value-key, or --row titles that are parameters, to sort by");
  std::vector<Entry> entries;
  for (const auto& arg : args) {
    const Source src = find_source(arg);
    Entry e;
    e.panel.state = read_picture(src, o.frame).state;
    if (!key.empty()) {
      e.key_value = param_value(src, key);
      e.panel.value = value_text(e.key_value);
    } else {
      e.panel.value = display_name(src);
    }
    if (o.no_label) e.panel.value.clear();
    entries.push_back(std::move(e));
  }
  if (o.sort)
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      const auto& x = a.key_value;
      const auto& y = b.key_value;
      if (x.is_number() && y.is_number()) return x.get<double>() < y.get<double>();
      if (x.is_number() != y.is_number()) return x.is_number();
      return x.dump() < y.dump();
    });
  std::vector<render::MontagePanel> panels;
  for (auto& e : entries) panels.push_back(std::move(e.panel));
  return panels;
}

int render_montage(const RenderOptions& o) {
  const fs::path out = o.montage;
  const std::string ext = lower_extension(out);
  if (ext != ".png" && ext != ".svg")
    throw std::invalid_argument("--montage " + o.montage + ": unknown extension '" + ext +
                                "'; use .png or .svg");
  std::vector<render::MontageRow> rows;
  if (!o.rows.empty()) {
    if (!o.inputs.empty())
      throw std::invalid_argument("render: INPUTs outside --row (" + o.inputs[0] +
                                  "); put every INPUT in a --row, or use no --row");
    for (const auto& r : o.rows) {
      if (r.size() < 2) throw std::invalid_argument("--row needs a title and at least one INPUT");
      const std::string key =
          !o.value_key.empty() ? o.value_key : (find_key(r[0]) ? r[0] : std::string());
      rows.push_back({r[0], montage_panels(o, {r.begin() + 1, r.end()}, key)});
    }
  } else {
    if (o.inputs.empty())
      throw std::invalid_argument("--montage " + o.montage + ": no INPUTs to draw");
    std::vector<render::MontagePanel> panels = montage_panels(o, o.inputs, o.value_key);
    const std::size_t per_row = o.columns > 0 ? static_cast<std::size_t>(o.columns) : panels.size();
    for (std::size_t i = 0; i < panels.size(); i += per_row) {
      render::MontageRow row;
      if (i == 0) row.title = o.title.empty() ? o.value_key : o.title;
      const std::size_t end = std::min(panels.size(), i + per_row);
      for (std::size_t k = i; k < end; ++k) row.panels.push_back(std::move(panels[k]));
      rows.push_back(std::move(row));
    }
  }
  render::MontageStyle style;
  style.panel_size = o.size.value_or(kPanelSize);
  style.view_half_width = o.view;
  style.springs = o.springs;
  make_parent(out);
  if (ext == ".svg")
    render::write_montage_svg(rows, style, out.string());
  else
    render::write_montage_png(rows, style, out.string());
  const render::MontageLayout layout(rows, style);
  say(o, "wrote " + out.string() + " (" + std::to_string(layout.rows()) + " x " +
             std::to_string(layout.columns()) + " panels, " + std::to_string(layout.width()) + "x" +
             std::to_string(layout.height()) + " px)");
  return 0;
}

// --- movie ------------------------------------------------------------------------------------

int render_movie(const RenderOptions& o) {
  if (o.inputs.size() != 1)
    throw std::invalid_argument("--movie " + o.movie + ": give one INPUT (a run directory or a " +
                                "trajectory), got " + std::to_string(o.inputs.size()));
  if (!render::is_movie_extension(o.movie))
    throw std::invalid_argument("--movie " + o.movie + ": unknown extension '" +
                                lower_extension(o.movie) + "'; use .mp4, .mov or .mkv");
  const int size = o.size.value_or(kMovieSize);
  if (size % 2 != 0)
    throw std::invalid_argument("--size " + std::to_string(size) +
                                ": a movie needs an even size (yuv420p)");
  const Source src = find_source(o.inputs[0]);
  if (!src.gsd)
    throw std::invalid_argument(o.inputs[0] + ": a movie needs a trajectory (trajectory.gsd)");
  if (src.spec_frame)
    throw std::invalid_argument(o.inputs[0] + ": a movie uses every frame; leave out \":K\"");
  const io::GsdReader reader(src.file.string());
  const std::int64_t n = reader.n_frames();
  if (n == 0) throw std::invalid_argument(o.inputs[0] + ": the trajectory is empty");
  const std::int64_t total = (n - 1) / o.every + 1;

  render::SnapshotStyle style = snapshot_style(o, kMovieSize);
  render::MovieOptions options;
  options.fps = o.fps;
  options.ffmpeg = o.ffmpeg;
  make_parent(o.movie);
  try {
    render::MovieWriter writer(o.movie, size, size, options);
    ProgressBar bar(total, "frames", !o.quiet);
    std::int64_t done = 0;
    for (std::int64_t k = 0; k < n; k += o.every) {
      const io::GsdFrame f = reader.read_frame(k);
      style.label = label_of(o, f.time);
      writer.add_frame(f.state, style);
      bar.update(++done);
    }
    writer.finish();
    bar.finish(done);
  } catch (const render::MovieError& e) {
    std::fprintf(stderr, "boidloop: error: %s\n", e.what());
    return 1;
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", o.fps);
  say(o, "wrote " + o.movie + " (" + std::to_string(total) + " frames at " + rate + " fps, " +
             std::to_string(size) + "x" + std::to_string(size) + " px)");
  return 0;
}

}  // namespace

std::string time_label(double t) {
  if (!std::isfinite(t)) return "";
  char buf[64];
  for (int digits = 1; digits <= 3; ++digits) {
    std::snprintf(buf, sizeof buf, "t = %.*f t_R", digits, t);
    const double scale = std::pow(10.0, digits);
    if (std::fabs(std::round(t * scale) - t * scale) < 1e-6 * std::max(1.0, std::fabs(t * scale)))
      break;
  }
  return buf;
}

int render_command(const RenderOptions& o) {
  if (!o.montage.empty()) return render_montage(o);
  if (!o.movie.empty()) return render_movie(o);
  return render_snapshot(o);
}

}  // namespace boidloop::cli
