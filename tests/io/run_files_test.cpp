#include "io/run_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/params_toml.hpp"
#include "io/atomic_file.hpp"
#include "io/input_limits.hpp"
#include "io/state_csv.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

TEST(RunStatus, SpellsAndParsesBothStatuses) {
  EXPECT_EQ(to_string(RunStatus::completed), "completed");
  EXPECT_EQ(to_string(RunStatus::failed), "failed");
  EXPECT_EQ(parse_run_status("failed"), RunStatus::failed);
  EXPECT_EQ(parse_run_status("completed"), RunStatus::completed);
  EXPECT_FALSE(parse_run_status("done"));
}

TEST(RunFiles, NamesEachFileInItsDirectory) {
  const RunFiles f("some/run");
  EXPECT_EQ(f.summary(), fs::path("some/run/summary.json"));
  EXPECT_EQ(f.config(), fs::path("some/run/config.toml"));
  EXPECT_EQ(f.trajectory(), fs::path("some/run/trajectory.gsd"));
  EXPECT_EQ(RunFiles::kAll.back(), RunFiles::kSummary);  // written last
  const SweepFiles s("sweep");
  EXPECT_EQ(s.plan(), fs::path("sweep/sweep.json"));
  EXPECT_EQ(s.run("p0001-r0").summary(), fs::path("sweep/p0001-r0/summary.json"));
}

// What `run --overwrite` may replace: the files of a run and of the commands that add to one.
TEST(RunFiles, KnowsTheFilesARunDirectoryMayHold) {
  for (const std::string_view name : RunFiles::kAll) EXPECT_TRUE(RunFiles::is_run_file(name));
  EXPECT_TRUE(RunFiles::is_run_file("analysis.json"));
  EXPECT_TRUE(RunFiles::is_run_file("trajectory.gsd.tmp"));
  EXPECT_TRUE(RunFiles::is_run_file(RunFiles::frame_png(120)));
  EXPECT_EQ(RunFiles::frame_png(120), "frame_120.png");
  for (const char* other : {"notes.txt", "frame_.png", "frame_1a.png", "frame_3.svg",
                            "summary.json.bak", ".tmp", "config.toml.tmp.tmp"})
    EXPECT_FALSE(RunFiles::is_run_file(other)) << other;
}

TEST(RunFiles, ARunsLockIsBesideItsDirectory) {
  EXPECT_EQ(RunFiles::lock_beside("runs/a"), fs::path("runs/.a.lock"));
  EXPECT_EQ(RunFiles::lock_beside("runs/a/"), fs::path("runs/.a.lock"));
  EXPECT_EQ(RunFiles::lock_beside("a"), fs::path(".a.lock"));
}

using RunFilesDir = testing::TempDirTest;

TEST_F(RunFilesDir, IsCompleteOnlyWithASummaryAndReadsIt) {
  const RunFiles f(dir_);
  EXPECT_FALSE(f.complete());
  EXPECT_THROW(f.read_summary(), InputError);
  std::ofstream(f.summary()) << "[1, 2]";
  EXPECT_TRUE(f.complete());
  try {
    f.read_summary();
    ADD_FAILURE() << "a JSON array read as a summary";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.summary().string()), std::string::npos) << e.what();
  }
  std::ofstream(f.summary()) << R"({"status": "completed"})";
  EXPECT_EQ(f.read_summary()["status"], "completed");
  EXPECT_FALSE(f.has_trajectory());
}

// A run's final_state.csv holds its config's particle counts: cut at a line end, it held fewer
// nodes and started a smaller run instead of failing.
TEST_F(RunFilesDir, AFinalStateMustBeTheRunsWhole) {
  const RunFiles f(dir_);
  Params p;
  p.n_boids = 2;
  p.n_nodes = 6;
  write_file_atomic(f.config(), params_toml(p));
  State s;
  s.resize(2, 6);
  for (int i = 0; i < 6; ++i) {
    s.nx[i] = std::cos(i);
    s.ny[i] = std::sin(i);
  }
  const std::string whole = state_to_csv(s);
  write_file_atomic(f.final_state(), whole);
  EXPECT_EQ(f.read_final_state(), s);
  EXPECT_EQ(read_state_file(f.final_state().string()), s);

  const auto error_of = [&](std::string_view text) {
    write_file_atomic(f.final_state(), text);
    for (const bool through_path : {false, true}) {
      try {
        if (through_path)
          read_state_file(f.final_state().string());
        else
          f.read_final_state();
        ADD_FAILURE() << "no error for " << text;
      } catch (const FormatError& e) {
        if (through_path) return std::string(e.what());
      }
    }
    return std::string();
  };
  // Cut at the end of a line: one node fewer.
  const std::string cut = whole.substr(0, whole.rfind('\n', whole.size() - 2) + 1);
  EXPECT_EQ(error_of(cut), f.final_state().string() +
                               ": 2 boids and 5 nodes, but the run's config.toml has n_boids = 2 "
                               "and n_nodes = 6: the file is cut short or is not this run's");
  // Cut inside the last line: the numbers still parse, but the line has no end.
  EXPECT_TRUE(Contains(error_of(whole.substr(0, whole.size() - 3)), "cut short: its last line"));
  EXPECT_TRUE(Contains(error_of(whole.substr(0, whole.size() - 1)), "cut short: its last line"));
  // Another run's state (more boids).
  State other;
  other.resize(3, 6);
  EXPECT_TRUE(Contains(error_of(state_to_csv(other)), "3 boids and 6 nodes"));

  // A state CSV elsewhere, or without a config beside it, is any state CSV.
  write_file_atomic(dir_ / "mine.csv", cut);
  EXPECT_EQ(read_state_file((dir_ / "mine.csv").string()).n_nodes(), 5);
  fs::remove(f.config());
  write_file_atomic(f.final_state(), cut);
  EXPECT_EQ(f.read_final_state().n_nodes(), 5);
}

// summary.json is read only up to the limit of a text file, and only when it is a regular file.
TEST_F(RunFilesDir, ASummaryIsReadWithinItsLimit) {
  const RunFiles f(dir_);
  std::ofstream(f.summary()) << R"({"status": "completed"})";
  fs::resize_file(f.summary(), kTextLimit + 1);
  try {
    f.read_summary();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "more than the 16 MiB a summary file may have")) << e.what();
  }
}

// Every command finds a run's files through RunFiles: no other source spells one of their names
// as a string literal.
TEST(RunFiles, NoOtherSourceSpellsAFileName) {
  const fs::path root = BOIDLOOP_SOURCE_DIR;
  for (const char* top : {"src", "python/src", "python/boidloop", "web/src"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      if (!entry.is_regular_file()) continue;
      const std::string rel = entry.path().lexically_relative(root).string();
      if (rel.starts_with("src/io/run_files.")) continue;
      std::ifstream in(entry.path());
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      std::vector<std::string_view> names(RunFiles::kAll.begin(), RunFiles::kAll.end());
      names.insert(names.end(), RunFiles::kLater.begin(), RunFiles::kLater.end());
      for (const std::string_view name : names) {
        for (const char quote : {'"', '\''}) {
          const std::string literal = quote + std::string(name) + quote;
          EXPECT_EQ(text.find(literal), std::string::npos) << rel << " spells " << literal;
        }
      }
      for (const std::string_view name : {SweepFiles::kPlan, SweepFiles::kResultsCsv,
                                          SweepFiles::kResultsJsonl, SweepFiles::kLock}) {
        const std::string literal = "\"" + std::string(name) + "\"";
        EXPECT_EQ(text.find(literal), std::string::npos) << rel << " spells " << literal;
      }
    }
  }
}

}  // namespace
}  // namespace boidloop::io
