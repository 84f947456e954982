// One run into one directory: the files of `boidloop run`, summary.json last, progress, and a
// run that turns non-finite recorded as failed rather than thrown.

#include "sweep/run_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "analysis/classify.hpp"
#include "core/errors.hpp"
#include "io/checkpoint.hpp"
#include "io/frame_log.hpp"
#include "io/gsd.hpp"

namespace boidloop::sweep {
namespace {

namespace fs = std::filesystem;

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_run_dir_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Params tiny() {
    Params p;
    p.n_boids = 20;
    p.n_nodes = 60;
    p.t_max = 0.1;  // 20 steps
    p.gsd_every = 0;
    return p;
  }

  fs::path dir_;
};

TEST_F(RunDirTest, WritesTheFilesOfRun) {
  EXPECT_FALSE(run_dir_complete(dir_));
  std::vector<std::int64_t> progress;
  RunDirOptions o;
  o.progress = [&](std::int64_t done) { progress.push_back(done); };
  const RunDirResult r = run_in_dir(dir_, tiny(), std::nullopt, o);
  for (const char* f : {"config.toml", "timeseries.csv", "final_state.csv", "checkpoint.bin",
                        "final.png", "summary.json"})
    EXPECT_TRUE(fs::is_regular_file(dir_ / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "trajectory.gsd"));  // gsd_every = 0
  EXPECT_TRUE(run_dir_complete(dir_));
  EXPECT_EQ(r.info.status, io::RunStatus::completed);
  EXPECT_EQ(r.info.steps, 20);
  EXPECT_EQ(r.first_step, 0);
  EXPECT_EQ(r.last_step, 20);
  EXPECT_EQ(r.summary["status"], "completed");
  EXPECT_EQ(r.summary["params"]["n_boids"], 20);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.front(), 0);
  EXPECT_EQ(progress.back(), 20);
  for (std::size_t i = 1; i < progress.size(); ++i) EXPECT_GT(progress[i], progress[i - 1]);
}

// The trajectory's frames hold the model's masses and log every observable of timeseries.csv and
// the boundary modes (io/frame_log.hpp).
TEST_F(RunDirTest, TrajectoryWhenAsked) {
  Params p = tiny();
  p.gsd_every = 10;
  run_in_dir(dir_, p, std::nullopt, {});
  ASSERT_TRUE(fs::is_regular_file(dir_ / "trajectory.gsd"));
  const io::GsdReader r((dir_ / "trajectory.gsd").string());
  ASSERT_EQ(r.n_frames(), 3);  // steps 0, 10, 20
  const State last = r.read_state(-1);
  const io::GsdLog want = io::frame_log(make_sample(last, 0.1), ModeSample{});
  const io::GsdLog got = r.read_frame(-1).log;
  ASSERT_EQ(got.size(), 21 + 1 + 2 * 40u);
  for (std::size_t k = 0; k < 21; ++k) EXPECT_EQ(got[k], want[k]) << got[k].first;
  const auto mass = r.file().read_doubles(*r.file().find(2, "particles/mass"));
  ASSERT_EQ(mass.size(), 80u);
  EXPECT_EQ(mass.front(), static_cast<float>(1.0 / 20));
  EXPECT_EQ(mass.back(), static_cast<float>(10.0 / 60));
}

// A restart beside a trajectory written when frames logged fewer observables goes on logging
// those: a GSD file's first frame fixes its log names.
TEST_F(RunDirTest, ATrajectoryWithFewerObservablesGoesOnWithThem) {
  Params p = tiny();
  p.gsd_every = 10;
  p.t_max = 0.05;  // 10 steps
  const fs::path first = dir_ / "first", old = dir_ / "old.gsd";
  run_in_dir(first, p, std::nullopt, {});
  {
    const io::GsdReader in((first / "trajectory.gsd").string());
    io::GsdWriter out(old.string());
    for (std::int64_t k = 0; k < in.n_frames(); ++k) {
      const io::GsdFrame f = in.read_frame(k);
      out.write_frame(f.state, f.time, {{"mean_speed", 1.0}, {"area", 2.0}});
    }
  }
  const io::Checkpoint c = io::read_checkpoint((first / "checkpoint.bin").string());
  RunDirOptions o;
  o.history = c.samples;
  o.history_trajectory = old.string();
  p.t_max = 0.1;
  run_in_dir(dir_ / "more", p, c.state, o);
  const io::GsdReader r((dir_ / "more" / "trajectory.gsd").string());
  ASSERT_EQ(r.n_frames(), 3);
  EXPECT_EQ(r.read_frame(0).log, (io::GsdLog{{"mean_speed", 1.0}, {"area", 2.0}}));
  const io::GsdLog last = r.read_frame(2).log;
  ASSERT_EQ(last.size(), 2u);
  EXPECT_EQ(last[0].first, "mean_speed");
  EXPECT_EQ(last[0].second, observe(r.read_state(2)).mean_speed);
}

TEST_F(RunDirTest, SameBitsWhateverTheThreads) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  fs::create_directories(a);
  fs::create_directories(b);
  RunDirOptions two;
  two.threads = 2;
  const auto ra = run_in_dir(a, tiny(), std::nullopt, {});
  const auto rb = run_in_dir(b, tiny(), std::nullopt, two);
  EXPECT_EQ(ra.summary["final"], rb.summary["final"]);
  EXPECT_EQ(ra.summary["analysis"], rb.summary["analysis"]);
}

TEST_F(RunDirTest, NonFiniteRunIsFailedWithItsLastGoodState) {
  Params p = tiny();
  p.dt = 0.5;  // far beyond the stability limit: the springs blow up
  p.t_max = 200;
  const RunDirResult r = run_in_dir(dir_, p, std::nullopt, {});
  EXPECT_EQ(r.info.status, io::RunStatus::failed);
  EXPECT_NE(r.info.message.find("nan"), std::string::npos) << r.info.message;
  EXPECT_LT(r.last_step, 400);
  EXPECT_TRUE(run_dir_complete(dir_));  // a failed run is finished too: its summary says why
  EXPECT_EQ(r.summary["status"], "failed");
}

TEST_F(RunDirTest, MakesAMissingDirectoryAndLeavesNoStagingBehind) {
  const fs::path target = dir_ / "new" / "run";
  run_in_dir(target, tiny(), std::nullopt, {});
  EXPECT_TRUE(run_dir_complete(target));
  std::vector<std::string> beside;
  for (const auto& e : fs::directory_iterator(target.parent_path()))
    beside.push_back(e.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"run"});
}

TEST_F(RunDirTest, ADirectoryHoldingFilesIsRefusedAndKept) {
  std::ofstream(dir_ / "notes.txt") << "mine\n";
  EXPECT_THROW(run_in_dir(dir_, tiny(), std::nullopt, {}), InputError);
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "config.toml"));
}

// A rerun with gsd_every = 0 once kept the old trajectory beside the new summary.
TEST_F(RunDirTest, ReplacingARunReplacesItWhole) {
  Params first = tiny();
  first.gsd_every = 10;
  first.seed = 1;
  run_in_dir(dir_, first, std::nullopt, {});
  ASSERT_TRUE(fs::exists(dir_ / "trajectory.gsd"));
  Params second = tiny();
  second.seed = 2;
  RunDirOptions o;
  o.existing = io::Existing::replace;
  const RunDirResult r = run_in_dir(dir_, second, std::nullopt, o);
  EXPECT_EQ(r.summary["seed"], 2);
  EXPECT_FALSE(fs::exists(dir_ / "trajectory.gsd"));
  EXPECT_TRUE(run_dir_complete(dir_));
}

TEST_F(RunDirTest, AFileThatIsNoRunsStopsAReplacement) {
  run_in_dir(dir_, tiny(), std::nullopt, {});
  std::ofstream(dir_ / "notes.txt") << "mine\n";
  RunDirOptions o;
  o.existing = io::Existing::replace;
  EXPECT_THROW(run_in_dir(dir_, tiny(), std::nullopt, o), InputError);
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
  EXPECT_TRUE(run_dir_complete(dir_));
}

TEST_F(RunDirTest, ARunThatThrowsLeavesTheTargetAsItWasAndNoStaging) {
  const fs::path target = dir_ / "run";
  State wrong;
  wrong.resize(3, 60);  // tiny() has 20 boids
  EXPECT_THROW(run_in_dir(target, tiny(), wrong, {}), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace boidloop::sweep
