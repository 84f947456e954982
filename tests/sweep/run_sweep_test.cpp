// Running a sweep in one process: every run in its directory, one sorted table, the plan, the
// same table whatever --jobs, and --resume after lost rows, lost summaries and half-written runs.

#include "sweep/run_sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "sweep/points.hpp"
#include "sweep/results.hpp"
#include "sweep/sweep_lock.hpp"

namespace boidloop::sweep {
namespace {

namespace fs = std::filesystem;

// Four tiny runs: two points times two replicas, 20 steps of 20 boids each.
const char* kSpec =
    "[sweep]\nreplicas = 2\nseed = 5\n"
    "[base.model]\nn_boids = 20\nn_nodes = 60\n[base.run]\nt_max = 0.1\n"
    "[vary.mass_ratio]\nvalues = [2, 10]\n";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The table without its wall_s column (the one value that differs between equal runs).
std::string without_wall(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

class RunSweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_run_sweep_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepReport sweep(const std::string& out, bool resume = false, int jobs = 1,
                    const char* text = kSpec) const {
    SweepOptions o;
    o.out = (dir_ / out).string();
    o.jobs = jobs;
    o.resume = resume;
    o.quiet = true;
    return run_sweep(parse_sweep_spec(text, "s.toml"), o);
  }

  fs::path dir_;
};

TEST_F(RunSweepTest, EveryRunInItsDirectoryAndOneSortedTable) {
  std::vector<std::pair<int, int>> progress;
  SweepOptions o;
  o.out = (dir_ / "out").string();
  o.jobs = 2;
  o.quiet = true;
  o.progress = [&](int done, int todo) { progress.emplace_back(done, todo); };
  const SweepReport r = run_sweep(parse_sweep_spec(kSpec, "s.toml"), o);
  EXPECT_EQ(r.total, 4);
  EXPECT_EQ(r.ran, 4);
  EXPECT_EQ(r.done_before, 0);
  EXPECT_EQ(r.failed, 0);
  ASSERT_EQ(progress.size(), 5u);
  EXPECT_EQ(progress.front(), std::make_pair(0, 4));
  EXPECT_EQ(progress.back(), std::make_pair(4, 4));

  const fs::path out = dir_ / "out";
  for (const char* d : {"p0000-r0", "p0000-r1", "p0001-r0", "p0001-r1"}) {
    EXPECT_TRUE(fs::is_regular_file(out / d / "summary.json")) << d;
    EXPECT_TRUE(fs::is_regular_file(out / d / "final.png")) << d;
    EXPECT_FALSE(fs::exists(out / d / "trajectory.gsd")) << d;
  }
  const std::string csv = read(out / "results.csv");
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line + "\n", csv_header(parse_sweep_spec(kSpec, "s.toml")));
  for (const char* start : {"0,0,p0000-r0,", "0,1,p0000-r1,", "1,0,p0001-r0,", "1,1,p0001-r1,"}) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind(start, 0), 0u) << line;
    EXPECT_NE(line.find(",completed,"), std::string::npos) << line;
  }
  EXPECT_FALSE(std::getline(in, line));

  const auto jsonl = read(out / "results.jsonl");
  EXPECT_EQ(std::count(jsonl.begin(), jsonl.end(), '\n'), 4);
  const auto plan = nlohmann::json::parse(read(out / "sweep.json"));
  ASSERT_EQ(plan["runs"].size(), 4u);
  EXPECT_EQ(plan["runs"][3]["dir"], "p0001-r1");
  EXPECT_EQ(plan["runs"][3]["seed"], derived_seed(5, 1, 1));
  // The run's own summary agrees with its row.
  const auto summary = nlohmann::json::parse(read(out / "p0001-r1" / "summary.json"));
  EXPECT_EQ(summary["params"]["seed"], derived_seed(5, 1, 1));
  EXPECT_DOUBLE_EQ(summary["params"]["mass_ratio"].get<double>(), 10.0);
}

TEST_F(RunSweepTest, SameTableWhateverTheJobs) {
  sweep("one", false, 1);
  sweep("three", false, 3);
  EXPECT_EQ(without_wall(read(dir_ / "one" / "results.csv")),
            without_wall(read(dir_ / "three" / "results.csv")));
}

TEST_F(RunSweepTest, NonEmptyOutNeedsResume) {
  sweep("out");
  try {
    sweep("out");
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the directory is not empty; use --resume"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RunSweepTest, ResumeOfAFinishedSweepRunsNothing) {
  sweep("out");
  const std::string before = read(dir_ / "out" / "results.csv");
  const SweepReport r = sweep("out", true);
  EXPECT_EQ(r.done_before, 4);
  EXPECT_EQ(r.ran, 0);
  EXPECT_EQ(read(dir_ / "out" / "results.csv"), before);
}

TEST_F(RunSweepTest, ResumeRecoversLostRowsAndRerunsUnfinishedRuns) {
  sweep("out");
  const fs::path out = dir_ / "out";
  const std::string full = read(out / "results.csv");
  // A kill after p0000-r1 finished but before its row was appended, while p0001-r0 was writing
  // its files into its staging directory (no summary yet), and before p0001-r1 started.
  {
    std::istringstream in(full);
    std::string line, kept;
    while (std::getline(in, line))
      if (line.rfind("0,1,", 0) != 0 && line.rfind("1,", 0) != 0) kept += line + "\n";
    std::ofstream(out / "results.csv", std::ios::trunc) << kept << "1,0,p0001-r0,12";  // torn
  }
  fs::rename(out / "p0001-r0", out / "p0001-r0.staging-4242");
  fs::remove(out / "p0001-r0.staging-4242" / "summary.json");
  fs::remove_all(out / "p0001-r1");
  const SweepReport r = sweep("out", true);
  EXPECT_FALSE(fs::exists(out / "p0001-r0.staging-4242"));
  EXPECT_EQ(r.done_before, 2);
  EXPECT_EQ(r.ran, 2);
  EXPECT_EQ(without_wall(read(out / "results.csv")), without_wall(full));
  // The recovered row is the one written at first, wall time and all.
  const auto at = full.find("\n0,1,") + 1;
  const std::string row01 = full.substr(at, full.find('\n', at) + 1 - at);
  EXPECT_NE(read(out / "results.csv").find(row01), std::string::npos) << row01;
}

// --resume deletes only what a sweep of its own wrote: a directory without a sweep.json is not a
// sweep's, and a run directory without a summary is not one of its runs.
TEST_F(RunSweepTest, ResumeRefusesADirectoryWithoutItsSweepJson) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "p0000-r0");
  std::ofstream(out / "p0000-r0" / "notes.txt") << "mine\n";
  try {
    sweep("out", true);
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no sweep.json"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(out / "p0000-r0" / "notes.txt"), "mine\n");
}

TEST_F(RunSweepTest, ResumeKeepsARunDirectoryItDidNotFinish) {
  sweep("out");
  const fs::path out = dir_ / "out";
  fs::remove(out / "p0001-r0" / "summary.json");
  std::ofstream(out / "p0001-r0" / "notes.txt") << "mine\n";
  try {
    sweep("out", true);
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("p0001-r0 holds no finished run"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read(out / "p0001-r0" / "notes.txt"), "mine\n");
  EXPECT_TRUE(fs::exists(out / "p0001-r0" / "config.toml"));
}

TEST_F(RunSweepTest, OneSweepAtATimeInADirectory) {
  sweep("out");
  const SweepLock other(dir_ / "out");  // as if another sweep were running there
  try {
    sweep("out", true);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another sweep"), std::string::npos) << e.what();
  }
}

TEST_F(RunSweepTest, ResumeOfADifferentSweepIsRefused) {
  sweep("out");
  const std::string other =
      "[sweep]\nreplicas = 2\nseed = 6\n"
      "[base.model]\nn_boids = 20\nn_nodes = 60\n[base.run]\nt_max = 0.1\n"
      "[vary.mass_ratio]\nvalues = [2, 10]\n";
  try {
    sweep("out", true, 1, other.c_str());
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a different sweep"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace boidloop::sweep
