#pragma once
// The files of a run directory and of a sweep directory: their names, and reading what a finished
// run left. Every command and the Python module find a run's files through here, so that a name
// is spelled once.

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/params.hpp"
#include "core/state.hpp"

namespace boidloop::io {

/// How a run ended, as summary.json's "status" says.
enum class RunStatus { completed, failed };

std::string_view to_string(RunStatus s);

/// The status spelled `text`, or nothing.
std::optional<RunStatus> parse_run_status(std::string_view text);

/// A run directory: what `boidloop run` writes and `sweep` writes for each of its runs.
class RunFiles {
 public:
  static constexpr std::string_view kConfig = "config.toml";
  static constexpr std::string_view kSummary = "summary.json";
  static constexpr std::string_view kTimeseries = "timeseries.csv";
  static constexpr std::string_view kModes = "modes.csv";  // complex boundary modes per sample
  static constexpr std::string_view kTrajectory = "trajectory.gsd";
  static constexpr std::string_view kFinalState = "final_state.csv";
  static constexpr std::string_view kCheckpoint = "checkpoint.bin";
  static constexpr std::string_view kFinalPng = "final.png";
  static constexpr std::string_view kAnalysis = "analysis.json";  // `analyze --write`, not a run
  /// Every file, in the order a run writes them (summary.json last: it marks a finished run).
  static constexpr std::array<std::string_view, 8> kAll{
      kConfig, kTimeseries, kModes, kTrajectory, kFinalState, kCheckpoint, kFinalPng, kSummary};
  /// The files written into a run directory later, by other commands.
  static constexpr std::array<std::string_view, 1> kLater{kAnalysis};

  explicit RunFiles(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path config() const { return dir_ / kConfig; }
  std::filesystem::path summary() const { return dir_ / kSummary; }
  std::filesystem::path timeseries() const { return dir_ / kTimeseries; }
  std::filesystem::path modes() const { return dir_ / kModes; }
  std::filesystem::path trajectory() const { return dir_ / kTrajectory; }
  std::filesystem::path final_state() const { return dir_ / kFinalState; }
  std::filesystem::path checkpoint() const { return dir_ / kCheckpoint; }
  std::filesystem::path final_png() const { return dir_ / kFinalPng; }
  std::filesystem::path analysis() const { return dir_ / kAnalysis; }

  /// `render`'s default snapshot of trajectory frame `frame`, beside the trajectory.
  static std::string frame_png(std::int64_t frame);

  /// True when `name` is one of the files a run or a later command (analyze --write, render)
  /// writes into a run directory, or its temporary: what `run --overwrite` may replace.
  static bool is_run_file(std::string_view name);

  /// The lock file a run on `dir` holds: ".NAME.lock" beside it (the directory itself is
  /// replaced whole when the run ends, so a lock inside it would go with it).
  static std::filesystem::path lock_beside(const std::filesystem::path& dir);

  /// True when the directory holds a summary.json: it is written last, so the run there ended.
  bool complete() const;
  bool has_trajectory() const;
  bool has_final_state() const;

  /// summary.json (at most kTextLimit bytes, io/input_limits.hpp), parsed; InputError naming the
  /// file when it is missing or not JSON.
  nlohmann::json read_summary() const;
  /// config.toml (ConfigError naming the file and line).
  Params read_config() const;
  /// final_state.csv (FormatError naming the file and line). The file must end in a newline, as a
  /// run writes it, and when config.toml is there, hold its n_boids boids and n_nodes nodes: else
  /// FormatError naming the file and both counts (it is cut short or not this run's).
  State read_final_state() const;

  /// The run directory of `csv` when it is a final_state.csv beside a config.toml, else nothing.
  static std::optional<RunFiles> of_final_state(const std::filesystem::path& csv);

 private:
  std::filesystem::path dir_;
};

/// A state CSV: read as RunFiles::read_final_state reads it when it is a run's final_state.csv
/// beside the run's config.toml, else as any state CSV (io::read_state_csv).
State read_state_file(const std::string& path);

/// A sweep directory: its plan, its tables, and one run directory per run.
class SweepFiles {
 public:
  static constexpr std::string_view kPlan = "sweep.json";
  static constexpr std::string_view kResultsCsv = "results.csv";
  static constexpr std::string_view kResultsJsonl = "results.jsonl";
  static constexpr std::string_view kLock = "sweep.lock";  // held by the sweep that writes here

  explicit SweepFiles(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path plan() const { return dir_ / kPlan; }
  std::filesystem::path results_csv() const { return dir_ / kResultsCsv; }
  std::filesystem::path results_jsonl() const { return dir_ / kResultsJsonl; }
  std::filesystem::path lock() const { return dir_ / kLock; }
  RunFiles run(std::string_view name) const { return RunFiles(dir_ / name); }

 private:
  std::filesystem::path dir_;
};

}  // namespace boidloop::io
