// `boidloop render --montage` as a user sees it: runs in rows of panels, and the messages and
// exit codes for bad input.

#include "cli/render_montage.hpp"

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
using testing::png_size;

class RenderMontage : public testing::RenderTest {};

TEST_F(RenderMontage, OfTwoRuns) {
  const fs::path a = make_run("a", {"d_align=0.5"});
  const fs::path b = make_run("b", {"d_align=0.1"});
  CliResult res = run({"render", "--montage", path("m.png").string(), "--value-key", "d_align",
                       "--sort", a.string(), b.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  // 240 px panels, 6 px gaps, a 31 px title band: 6 + 2 * 246 by 6 + 31 + 240 + 6.
  EXPECT_EQ(png_size(read("m.png")), std::make_pair(498, 283));
  EXPECT_TRUE(contains(res.err, "1 x 2 panels")) << res;

  res = run({"render", "--montage", path("rows.png").string(), "--size", "100", "--row", "d_align",
             a.string(), b.string(), "--row", "other runs", b.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  // 100 px panels, a 16 px band: 6 + 2 * 106 by 6 + 2 * (16 + 100 + 6).
  EXPECT_EQ(png_size(read("rows.png")), std::make_pair(218, 250));

  res = run({"render", "--montage", path("cols.svg").string(), "--columns", "1", a.string(),
             b.string(), "-q"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_TRUE(contains(read("cols.svg"), "<svg"));
  for (const auto& f : all_files()) EXPECT_FALSE(f.ends_with(".tmp")) << f;
}

TEST_F(RenderMontage, BadInput) {
  const fs::path a = make_run("a");
  expect_refused(
      {"render", "--montage", path("m.png").string(), "--value-key", "d_algin", a.string()},
      {"d_algin", "did you mean 'd_align'"});
  expect_refused({"render", "--montage", path("m.jpg").string(), a.string()}, {"m.jpg"});
  expect_refused({"render", "--montage", path("m.png").string()}, {"no INPUTs"});
  expect_refused({"render", "--montage", path("m.png").string(), a.string(), path("x").string()},
                 {"x", "no such file"});
  expect_refused({"render", "--montage", path("m.png").string(), "--sort", a.string()}, {"--sort"});
}

}  // namespace
}  // namespace boidloop::cli
