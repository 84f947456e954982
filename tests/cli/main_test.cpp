// The top level of the binary: help, version, and what happens without a usable subcommand.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;
using testing::partial_outputs;

using MainCommand = CliTest;

TEST_F(MainCommand, HelpExitsZeroAndListsTheCommands) {
  const auto r = run({"--help"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "run")) << r;
  EXPECT_TRUE(contains(r.out, "info")) << r;
  EXPECT_TRUE(contains(r.out, "Exit status: 0 success, 1 the simulation failed")) << r;
  EXPECT_TRUE(contains(r.out, "2 bad input")) << r;
  EXPECT_TRUE(contains(r.out, "3 the environment failed")) << r;
}

TEST_F(MainCommand, ShortHelpFlagWorks) {
  const auto r = run({"-h"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "Subcommands")) << r;
}

TEST_F(MainCommand, RunHelpMentionsSet) {
  const auto r = run({"run", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "--set")) << r;
}

TEST_F(MainCommand, VersionExitsZero) {
  const auto r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_FALSE(r.out.empty()) << r;
}

TEST_F(MainCommand, NoSubcommandExitsTwo) {
  const auto r = run({});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.signal, 0) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_FALSE(r.err.empty()) << r;
  EXPECT_EQ(partial_outputs(dir()), std::vector<std::string>{});
  EXPECT_FALSE(std::filesystem::exists(path("runs")));
}

TEST_F(MainCommand, UnknownSubcommandExitsTwo) {
  const auto r = run({"simulate"});
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(r.out.empty()) << r;
  EXPECT_FALSE(r.err.empty()) << r;
}

TEST_F(MainCommand, DefaultOutDirIsUnderRuns) {
  const auto r = run({"run", "--set", "t_max=0.05", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  ASSERT_TRUE(std::filesystem::is_directory(path("runs")));
  int dirs = 0;
  for (const auto& e : std::filesystem::directory_iterator(path("runs"))) {
    ++dirs;
    EXPECT_TRUE(std::filesystem::is_regular_file(e.path() / "summary.json")) << e.path();
  }
  EXPECT_EQ(dirs, 1);
}

}  // namespace
}  // namespace boidloop::cli
