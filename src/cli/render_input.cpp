#include "cli/render_input.hpp"

#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/errors.hpp"
#include "io/file_name.hpp"
#include "io/gsd.hpp"
#include "io/run_files.hpp"
#include "io/state_csv.hpp"
#include "io/text_file.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

RenderInput find_render_input(const std::string& arg) {
  RenderInput s;
  s.arg = arg;
  std::error_code ec;
  if (fs::is_directory(arg, ec)) {
    s.run_dir = arg;
    const io::RunFiles files(s.run_dir);
    if (files.has_trajectory()) {
      s.file = files.trajectory();
      s.gsd = true;
    } else if (files.has_final_state()) {
      s.file = files.final_state();
    } else {
      throw InputError(arg + ": not a run directory (no " + std::string(io::RunFiles::kTrajectory) +
                       " nor " + std::string(io::RunFiles::kFinalState) + ")");
    }
    return s;
  }
  const auto [path, frame] = io::split_frame_spec(arg);
  s.file = path;
  s.run_dir = s.file.parent_path().empty() ? fs::path(".") : s.file.parent_path();
  const std::string ext = io::lower_extension(s.file);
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
  const fs::path p = io::RunFiles(run_dir).summary();
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  const std::string text = io::read_text(p.string(), "summary file", io::kTextLimit);
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

Picture read_picture(const RenderInput& s, std::optional<std::int64_t> frame) {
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
  p.state = io::read_state_file(s.file.string());
  if (s.file.filename() == io::RunFiles::kFinalState) {
    if (auto j = read_summary(s.run_dir); j && j->contains("t") && (*j)["t"].is_number())
      p.time = (*j)["t"].get<double>();
  }
  return p;
}

}  // namespace boidloop::cli
