#include "io/run_files.hpp"

#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/input_limits.hpp"
#include "io/state_csv.hpp"
#include "io/text_file.hpp"

namespace boidloop::io {

namespace fs = std::filesystem;

std::string_view to_string(RunStatus s) {
  return s == RunStatus::completed ? "completed" : "failed";
}

std::optional<RunStatus> parse_run_status(std::string_view text) {
  for (const RunStatus s : {RunStatus::completed, RunStatus::failed})
    if (to_string(s) == text) return s;
  return std::nullopt;
}

namespace {
bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
}  // namespace

namespace {
constexpr std::string_view kFramePrefix = "frame_";
constexpr std::string_view kFrameSuffix = ".png";

bool is_frame_png(std::string_view name) {
  if (!name.starts_with(kFramePrefix) || !name.ends_with(kFrameSuffix)) return false;
  const std::string_view digits =
      name.substr(kFramePrefix.size(), name.size() - kFramePrefix.size() - kFrameSuffix.size());
  return !digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos;
}
}  // namespace

std::string RunFiles::frame_png(std::int64_t frame) {
  std::string name(kFramePrefix);
  name += std::to_string(frame);
  name += kFrameSuffix;
  return name;
}

bool RunFiles::is_run_file(std::string_view name) {
  constexpr std::string_view tmp = ".tmp";
  if (name.ends_with(tmp)) name.remove_suffix(tmp.size());
  if (is_frame_png(name)) return true;
  for (const std::string_view f : kAll)
    if (name == f) return true;
  for (const std::string_view f : kLater)
    if (name == f) return true;
  return false;
}

fs::path RunFiles::lock_beside(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  std::string name(1, '.');  // piece by piece: GCC 12 sees a false overlap in "." + std::string
  name += d.filename().string();
  name += ".lock";
  return d.parent_path() / name;
}

bool RunFiles::complete() const {
  return is_file(summary());
}

bool RunFiles::has_trajectory() const {
  return is_file(trajectory());
}

bool RunFiles::has_final_state() const {
  return is_file(final_state());
}

nlohmann::json RunFiles::read_summary() const {
  const std::string path = summary().string();
  const std::string text = read_text(path, "summary file", kTextLimit);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(path + ": not a JSON object (a summary.json of boidloop run)");
  return j;
}

Params RunFiles::read_config() const {
  return load_config(config().string());
}

State RunFiles::read_final_state() const {
  const std::string path = final_state().string();
  const std::string text = read_text<FormatError>(path, "state file", kStateCsvLimit);
  // A run writes the file whole, every line ended.
  if (!text.empty() && text.back() != '\n')
    throw FormatError(path + ": cut short: its last line has no end (" +
                      std::to_string(text.size()) +
                      " bytes); a run writes final_state.csv whole, ending in a newline");
  State s = parse_state_csv(text, path);
  if (!is_file(config())) return s;
  const Params p = read_config();
  if (s.n_boids() != p.n_boids || s.n_nodes() != p.n_nodes)
    throw FormatError(path + ": " + std::to_string(s.n_boids()) + " boids and " +
                      std::to_string(s.n_nodes()) + " nodes, but the run's " +
                      std::string(kConfig) + " has n_boids = " + std::to_string(p.n_boids) +
                      " and n_nodes = " + std::to_string(p.n_nodes) +
                      ": the file is cut short or is not this run's");
  return s;
}

std::optional<RunFiles> RunFiles::of_final_state(const fs::path& csv) {
  if (csv.filename() != kFinalState) return std::nullopt;
  RunFiles run(csv.parent_path().empty() ? fs::path(".") : csv.parent_path());
  if (!is_file(run.config())) return std::nullopt;
  return run;
}

State read_state_file(const std::string& path) {
  if (const auto run = RunFiles::of_final_state(path)) return run->read_final_state();
  return read_state_csv(path);
}

}  // namespace boidloop::io
