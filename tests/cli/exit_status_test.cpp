// Exit statuses: the mapping of exceptions, and each status from each command that can give it
// (bad input 2, an --out that cannot be made 3, a run that turns non-finite 1; a missing ffmpeg
// is render's, in its movie tests).

#include "cli/exit_status.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <new>

#include "cli/cli_test_support.hpp"
#include "core/checks.hpp"
#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/state_csv.hpp"
#include "render/movie.hpp"

namespace boidloop::cli {
namespace {

using testing::CliResult;
using testing::CliTest;
using testing::contains;

TEST(ExitStatusOf, MapsEachKindOfFailure) {
  EXPECT_EQ(exit_status_of(NonFiniteError("x")), ExitStatus::simulation_failed);
  EXPECT_EQ(exit_status_of(io::ConfigError("x")), ExitStatus::bad_input);
  EXPECT_EQ(exit_status_of(io::FormatError("x")), ExitStatus::bad_input);
  EXPECT_EQ(exit_status_of(InputError("x")), ExitStatus::bad_input);
  EXPECT_EQ(exit_status_of(EnvironmentError("x")), ExitStatus::environment);
  EXPECT_EQ(exit_status_of(render::MovieError("x")), ExitStatus::environment);
  EXPECT_EQ(exit_status_of(std::bad_alloc()), ExitStatus::environment);
  EXPECT_EQ(exit_status_of(std::filesystem::filesystem_error("x", std::error_code())),
            ExitStatus::environment);
  EXPECT_EQ(exit_status_of(std::invalid_argument("x")), ExitStatus::bad_input);
  EXPECT_EQ(code(ExitStatus::environment), 3);
}

class ExitStatusCli : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write("a_file", "x");  // an --out below it cannot be made, even by root
    write("bad.toml", "[model]\nd_align = -1\n");
    // Springs this stiff break their stability limit a thousandfold: allowed, they turn
    // non-finite within 100 steps.
    write("blow.toml", "[model]\nn_boids = 50\nk_spring = 1e9\n[run]\nt_max = 1.0\n");
    write("sweep.toml",
          "[sweep]\nname = \"s\"\nbase = \"blow.toml\"\nallow_unstable = true\n"
          "[vary.d_align]\nvalues = [0.2]\n");
    write("bad_sweep.toml", "[sweep]\nname = \"s\"\n[vary.d_align]\nvalues = [-1.0]\n");
  }
  void expect(const CliResult& r, ExitStatus s, std::string_view said) {
    EXPECT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, code(s)) << r;
    EXPECT_TRUE(contains(r.err, said)) << r;
  }
  std::string out_below_a_file() { return path("a_file/out").string(); }
};

TEST_F(ExitStatusCli, Run) {
  expect(run({"run", "bad.toml", "--quiet", "--out", path("r1").string()}), ExitStatus::bad_input,
         "d_align = -1");
  expect(run({"run", "--set", "t_max=0.1", "--quiet", "--out", out_below_a_file()}),
         ExitStatus::environment, "a_file");
  expect(run({"run", "blow.toml", "--quiet", "--allow-unstable", "--out", path("r2").string()}),
         ExitStatus::simulation_failed, "non-finite");
}

TEST_F(ExitStatusCli, Sweep) {
  expect(run({"sweep", "bad_sweep.toml", "--quiet", "--out", path("s1").string()}),
         ExitStatus::bad_input, "d_align = -1");
  expect(run({"sweep", "sweep.toml", "--quiet", "--out", out_below_a_file()}),
         ExitStatus::environment, "a_file");
  expect(run({"sweep", "sweep.toml", "--quiet", "--out", path("s2").string()}),
         ExitStatus::simulation_failed, "1 of 1 runs failed");
}

TEST_F(ExitStatusCli, Render) {
  expect(run({"render", path("nowhere").string()}), ExitStatus::bad_input, "nowhere");
  ASSERT_EQ(run({"run", "--set", "t_max=0.1", "--quiet", "--out", path("r").string()}).exit_code,
            0);
  expect(run({"render", path("r").string(), "--out", out_below_a_file() + "/f.png"}),
         ExitStatus::environment, "a_file");
}

TEST_F(ExitStatusCli, Paper) {
  expect(run({"paper", "fig9", "--out", path("p").string()}), ExitStatus::bad_input, "fig9");
  expect(run({"paper", "fig3", "--quick", "--out", out_below_a_file()}), ExitStatus::environment,
         "a_file");
}

TEST_F(ExitStatusCli, Analyze) {
  expect(run({"analyze", path("nowhere").string()}), ExitStatus::bad_input, "nowhere");
  ASSERT_EQ(run({"run", "--set", "t_max=0.1", "--quiet", "--out", path("r").string()}).exit_code,
            0);
  expect(run({"analyze", path("r").string(), "--set", "window=-1"}), ExitStatus::bad_input,
         "window = -1");
  // The temporary name of analysis.json taken by a directory: it cannot be written.
  std::filesystem::create_directories(path("r/analysis.json.tmp/x"));
  expect(run({"analyze", path("r").string(), "--write"}), ExitStatus::environment, "analysis");
}

}  // namespace
}  // namespace boidloop::cli
