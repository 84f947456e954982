// `boidloop run` killed (SIGKILL) at random moments, into a fresh directory and over an existing
// run with --overwrite. After every kill: no directory holds files of two runs, none that looks
// complete (a summary.json) lacks a file, and a replaced run survives every kill before the new
// one is in place.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliTest;
using testing::read_file;

using Files = std::map<std::string, std::string>;  // name -> bytes

Files files_of(const fs::path& dir) {
  Files f;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    f[e.path().filename().string()] = read_file(e.path());
  return f;
}

// A run's arguments: seed 1 writes a trajectory, seed 2 does not (a rerun with gsd_every = 0
// once kept the old trajectory beside its new summary).
std::vector<std::string> run_args(int seed, const std::string& out, bool overwrite) {
  std::vector<std::string> a{"run",         "--quiet", "--threads",
                             "1",           "--seed",  std::to_string(seed),
                             "--set",       "t_max=2", "--set",
                             "n_boids=200", "--set",   seed == 1 ? "gsd_every=100" : "gsd_every=0",
                             "--out",       out};
  if (overwrite) a.push_back("--overwrite");
  return a;
}

class KillRun : public CliTest {
 protected:
  // Runs `args` and kills it after `delay`; true when the kill came before it ended.
  bool run_and_kill(const std::vector<std::string>& args, std::chrono::microseconds delay) {
    const pid_t pid =
        testing::spawn_binary(args, dir(), path(".capture/out.txt"), path(".capture/err.txt"));
    if (pid < 0) return false;
    std::this_thread::sleep_for(delay);
    ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFSIGNALED(status);
  }

  // Beside the run directories of the test, a killed run leaves only its staging directory and
  // its lock file: nothing that looks like a run.
  void expect_nothing_else_beside(const std::string& out) {
    for (const auto& e : fs::directory_iterator(dir())) {
      const std::string name = e.path().filename().string();
      if (name == ".capture" || name == "old" || name == "fresh" || name == "over" ||
          name == ".fresh.lock" || name == ".over.lock")
        continue;
      EXPECT_TRUE(name.starts_with(out + ".staging-")) << name;
    }
  }

  // A directory that looks complete is: every file of a run with the seed of its summary.
  void expect_whole_run(const Files& f, int seed) {
    for (const char* name : {"config.toml", "summary.json", "timeseries.csv", "final_state.csv",
                             "checkpoint.bin", "final.png"})
      EXPECT_EQ(f.count(name), 1u) << name;
    const auto summary = nlohmann::json::parse(f.at("summary.json"));
    EXPECT_EQ(summary["seed"], seed);
    EXPECT_NE(f.at("config.toml").find("\nseed = " + std::to_string(seed) + " "),
              std::string::npos);
    EXPECT_EQ(f.count("trajectory.gsd"), seed == 1 ? 1u : 0u);
    for (const auto& [name, bytes] : f) EXPECT_FALSE(name.ends_with(".tmp")) << name;
  }

  void remove_beside(const std::string& out) {
    for (const auto& e : fs::directory_iterator(dir())) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(out + ".staging-")) fs::remove_all(e.path());
    }
  }
};

TEST_F(KillRun, NeverLeavesAMixedOrIncompleteDirectory) {
  // How long a whole run takes here: the kills fall over all of it and a little after.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(run_args(1, "old", false)).exit_code, 0);
  const auto whole =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  const Files old_run = files_of(path("old"));
  expect_whole_run(old_run, 1);

  std::mt19937_64 rng(20261216);
  std::uniform_int_distribution<std::int64_t> moment(0, whole.count() * 6 / 5);
  constexpr int kTrials = 40;  // 80 kills in all
  int fresh_killed = 0, fresh_done = 0, replace_killed = 0, replace_done = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    // Into a fresh directory.
    fs::remove_all(path("fresh"));
    const bool killed =
        run_and_kill(run_args(2, "fresh", false), std::chrono::microseconds(moment(rng)));
    if (fs::exists(path("fresh") / "summary.json")) {
      expect_whole_run(files_of(path("fresh")), 2);
      ++fresh_done;
    } else {
      EXPECT_FALSE(fs::exists(path("fresh"))) << "trial " << trial;
      fresh_killed += killed ? 1 : 0;
    }
    expect_nothing_else_beside("fresh");
    remove_beside("fresh");

    // Over the old run: the old one whole, or the new one whole.
    fs::remove_all(path("over"));
    fs::copy(path("old"), path("over"));
    const bool killed_over =
        run_and_kill(run_args(2, "over", true), std::chrono::microseconds(moment(rng)));
    const Files now = files_of(path("over"));
    ASSERT_EQ(now.count("summary.json"), 1u) << "trial " << trial << ": no run at all";
    const int seed = nlohmann::json::parse(now.at("summary.json"))["seed"];
    if (seed == 1) {
      EXPECT_EQ(now, old_run) << "trial " << trial << ": the old run changed";
      replace_killed += killed_over ? 1 : 0;
    } else {
      expect_whole_run(now, 2);
      ++replace_done;
    }
    expect_nothing_else_beside("over");
    remove_beside("over");
    if (HasFailure()) break;
  }
  // Both outcomes happened often enough for the checks above to mean something.
  EXPECT_GE(fresh_killed, 5) << fresh_done << " finished";
  EXPECT_GE(replace_killed, 5) << replace_done << " finished";
  std::printf("kills: fresh %d killed, %d done; overwrite %d killed, %d done\n", fresh_killed,
              fresh_done, replace_killed, replace_done);
}

}  // namespace
}  // namespace boidloop::cli
