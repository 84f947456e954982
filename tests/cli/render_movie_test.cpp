// `boidloop render --movie` as a user sees it: a trajectory through ffmpeg, and the messages and
// exit codes for bad input or a missing encoder.

#include "cli/render_movie.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/render_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::capture;
using testing::CliResult;
using testing::contains;
using testing::find_program;

class RenderMovie : public testing::RenderTest {};

TEST_F(RenderMovie, OfARun) {
  if (!find_program("ffmpeg") || !find_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg or ffprobe is not installed (scripts/install-deps installs them)";
  const fs::path r = make_run("r");
  const CliResult res = run(
      {"render", "--movie", path("m.mp4").string(), "--size", "128", "--fps", "10", r.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_TRUE(contains(res.err, "6 frames")) << res;
  const std::string probe = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      path("m.mp4").string() + "'");
  EXPECT_EQ(probe, "128,128,6\n");

  const CliResult every = run({"render", "--movie", path("e.mkv").string(), "--size", "64",
                               "--every", "2", "-q", (r / "trajectory.gsd").string()});
  EXPECT_EQ(every.exit_code, 0) << every;
  const std::string probe2 = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      path("e.mkv").string() + "'");
  EXPECT_EQ(probe2, "64,64,3\n");
  for (const auto& f : all_files()) EXPECT_FALSE(f.find(".tmp.") != std::string::npos) << f;
}

TEST_F(RenderMovie, WithoutFfmpegFailsCleanly) {
  const fs::path r = make_run("r");
  const auto before = all_files();
  const CliResult res = run({"render", "--movie", path("m.mp4").string(), "--ffmpeg",
                             path("no/ffmpeg").string(), r.string()});
  EXPECT_TRUE(res.exited) << res;
  EXPECT_EQ(res.exit_code, 3) << res;  // the environment: no ffmpeg
  EXPECT_TRUE(contains(res.err, "no/ffmpeg")) << res;
  EXPECT_TRUE(contains(res.err, "m.mp4")) << res;
  EXPECT_EQ(all_files(), before);
}

TEST_F(RenderMovie, BadInput) {
  const fs::path r = make_run("r");
  expect_refused({"render", "--movie", path("m.mp4").string(), "--size", "101", r.string()},
                 {"101", "even"});
  expect_refused({"render", "--movie", path("m.gif").string(), r.string()}, {"m.gif"});
  expect_refused({"render", "--movie", path("m.mp4").string(), (r / "final_state.csv").string()},
                 {"final_state.csv", "trajectory"});
  expect_refused({"render", "--movie", path("m.mp4").string(), "--frame", "2", r.string()},
                 {"--frame"});
}

}  // namespace
}  // namespace boidloop::cli
