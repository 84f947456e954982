// `boidloop render`: its options, which go together and which do not, and its help.

#include "cli/render_command.hpp"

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

class RenderCommand : public testing::RenderTest {};

TEST_F(RenderCommand, OptionsThatGoTogetherOrNot) {
  const fs::path r = make_run("r");
  expect_refused({"render", r.string(), "--fps", "5"}, {"--fps", "--movie"});
  expect_refused({"render", r.string(), "--label", "a", "--no-label"}, {"--no-label"});
  expect_refused({"render", "--row", "t", r.string()}, {"--row", "--montage"});
  expect_refused({"render", "--montage", path("m.png").string(), "--movie", path("m.mp4").string(),
                  r.string()},
                 {"--movie", "--montage"});
}

TEST_F(RenderCommand, HelpShowsTheThreeForms) {
  const CliResult res = run({"render", "--help"});
  EXPECT_EQ(res.exit_code, 0) << res;
  for (const char* s : {"--montage", "--row", "--columns", "--value-key", "--movie", "--fps",
                        "--every", "--frame", "--springs", "Examples:"})
    EXPECT_TRUE(contains(res.out, s)) << s;
}

}  // namespace
}  // namespace boidloop::cli
