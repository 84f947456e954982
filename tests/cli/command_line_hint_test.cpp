#include "cli/command_line_hint.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::contains;

// A command line like boidloop's: two commands with options of their own.
class Hint : public ::testing::Test {
 protected:
  void SetUp() override {
    CLI::App* run = app_.add_subcommand("run", "one run");
    run->add_option("--t-max", t_max_);
    run->add_option("--out,-o", out_);
    app_.add_subcommand("sweep", "many runs")->add_option("--jobs,-j", jobs_);
  }
  std::string hint(const std::vector<std::string>& args) { return command_line_hint(app_, args); }

  CLI::App app_;
  double t_max_ = 0;
  std::string out_;
  int jobs_ = 0;
};

TEST_F(Hint, AnUnknownCommandGetsTheNearestOrTheList) {
  EXPECT_EQ(hint({"rn"}), "boidloop: unknown command 'rn'; did you mean 'run'?\n");
  EXPECT_EQ(hint({"--quiet", "swep", "x.toml"}),
            "boidloop: unknown command 'swep'; did you mean 'sweep'?\n");
  EXPECT_EQ(hint({"xyzzy"}), "boidloop: unknown command 'xyzzy'; the commands are run, sweep\n");
}

TEST_F(Hint, AnUnknownOptionOfACommandGetsTheNearestOfThatCommand) {
  EXPECT_EQ(hint({"run", "--tmax", "5"}),
            "boidloop run: unknown option '--tmax'; did you mean '--t-max'?\n");
  EXPECT_EQ(hint({"run", "--t-maxx=5"}),
            "boidloop run: unknown option '--t-maxx'; did you mean '--t-max'?\n");
  // --jobs is sweep's, not run's: no suggestion from another command.
  EXPECT_FALSE(contains(hint({"run", "--jobz"}), "--jobs"));
  EXPECT_EQ(hint({"sweep", "--jobz", "2"}),
            "boidloop sweep: unknown option '--jobz'; did you mean '--jobs'?\n");
}

TEST_F(Hint, KnownWordsAndNumbersGetNone) {
  EXPECT_EQ(hint({"run", "--t-max", "5", "-o", "x"}), "");
  EXPECT_EQ(hint({"run", "--t-max", "-5"}), "");  // a value, not an option
  EXPECT_EQ(hint({}), "");
  EXPECT_EQ(hint({"--version"}), "");
  EXPECT_EQ(hint({"run", "--completely-unrelated"}), "");
}

class HintCli : public testing::CliTest {};

TEST_F(HintCli, TheCommandSuggestsAndExitsTwo) {
  const auto r = run({"rn"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "did you mean 'run'?")) << r;
  const auto o = run({"run", "--tmax", "5", "--out", path("x").string()});
  EXPECT_EQ(o.exit_code, 2) << o;
  EXPECT_TRUE(contains(o.err, "unknown option '--tmax'; did you mean '--t-max'?")) << o;
}

}  // namespace
}  // namespace boidloop::cli
