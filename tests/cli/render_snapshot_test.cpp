// `boidloop render INPUT` as a user sees it: one frame as PNG or SVG, and the messages and exit
// codes for bad input.

#include "cli/render_snapshot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/render_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::contains;
using testing::kFrames;
using testing::png_size;

class RenderSnapshot : public testing::RenderTest {};

TEST_F(RenderSnapshot, OfTheLastFrameByDefault) {
  const fs::path r = make_run("r");
  const CliResult res = run({"render", r.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  const std::string name = "frame_" + std::to_string(kFrames - 1) + ".png";
  EXPECT_TRUE(contains(res.err, name)) << res;
  EXPECT_EQ(png_size(testing::read_file(r / name)), std::make_pair(800, 800));
  for (const auto& f : all_files()) EXPECT_FALSE(f.ends_with(".tmp")) << f;
}

TEST_F(RenderSnapshot, PngAndSvgOfChosenFrames) {
  const fs::path r = make_run("r");
  CliResult res = run({"render", r.string(), "--frame", "2", "--out", path("f2.png").string(),
                       "--size", "300", "--springs", "--quiet"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_EQ(res.err, "");
  EXPECT_EQ(png_size(read("f2.png")), std::make_pair(300, 300));

  res = run({"render", (r / "trajectory.gsd:-2").string(), "--out", path("f.svg").string(),
             "--label", "hello"});
  EXPECT_EQ(res.exit_code, 0) << res;
  const std::string svg = read("f.svg");
  EXPECT_TRUE(contains(svg, "<svg")) << svg.substr(0, 200);

  res = run({"render", (r / "final_state.csv").string(), "--no-label", "-q"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_EQ(png_size(testing::read_file(r / "final_state.png")), std::make_pair(800, 800));
}

TEST_F(RenderSnapshot, BadInputIsRefusedNamingIt) {
  const fs::path r = make_run("r");
  const std::string gsd = (r / "trajectory.gsd").string();
  expect_refused({"render", r.string(), "--frame", "99"}, {"trajectory.gsd", "99", "6 frames"});
  expect_refused({"render", gsd + ":-7"}, {"trajectory.gsd", "-7"});
  expect_refused({"render", gsd + ":1", "--frame", "2"}, {"trajectory.gsd", "twice"});
  expect_refused({"render", r.string(), "--out", path("x.jpg").string()}, {"x.jpg", ".jpg"});
  expect_refused({"render", path("missing").string()}, {"missing", "no such file"});
  expect_refused({"render", (r / "config.toml").string()}, {"config.toml", "not a run"});
  expect_refused({"render", (r / "final_state.csv").string(), "--frame", "3"},
                 {"final_state.csv", "one state"});
  expect_refused({"render", r.string(), r.string()}, {"one INPUT", "--montage"});
}

}  // namespace
}  // namespace boidloop::cli
