// `boidloop paper` as a user sees it: the figure that needs no runs (fig3), and the messages and
// exit codes for bad input. The figures that need runs are checked on the --quick run's data by
// tests/python/test_paper_findings.py.

#include "cli/paper_command.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

TEST(PaperCommand, AllIsTheFourFiguresAndTheScalingsInOrder) {
  EXPECT_EQ(paper_figures("all"),
            (std::vector<std::string>{"fig1", "fig2", "fig3", "fig4", "scaling"}));
  EXPECT_EQ(paper_figures("scaling"), (std::vector<std::string>{"scaling"}));
  EXPECT_EQ(paper_figures("fig2"), (std::vector<std::string>{"fig2"}));
  EXPECT_EQ(paper_figures("theory"), (std::vector<std::string>{"theory"}));
  EXPECT_EQ(paper_figures("soft_quarter"), (std::vector<std::string>{"soft_quarter"}));
  EXPECT_EQ(paper_figures("locomotion"), (std::vector<std::string>{"locomotion"}));
  EXPECT_EQ(paper_figures("noise"), (std::vector<std::string>{"noise"}));
  EXPECT_THROW(paper_figures("fig5"), std::invalid_argument);
}

using PaperCli = CliTest;

TEST_F(PaperCli, Fig3DrawsThePngBesideItsTables) {
  const auto r = run({"paper", "fig3", "--out", "p", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* f : {"p/fig3/fig3.png", "p/fig3/phase_velocity.csv", "p/fig3/crossings.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(path(f))) << f;
  EXPECT_EQ(read("p/fig3/fig3.png").substr(1, 3), "PNG");
  EXPECT_FALSE(std::filesystem::exists(path("p/runs"))) << "fig3 runs nothing";
}

TEST_F(PaperCli, UnknownFigureAndBadJobsAreBadInput) {
  auto r = run({"paper", "fig5", "--out", "p"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "fig5")) << r;
  r = run({"paper", "fig3", "--out", "p", "--jobs", "0"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--jobs")) << r;
  r = run({"paper", "fig3"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--out")) << r;
  write("a_file", "x");
  r = run({"paper", "fig3", "--out", "a_file"});
  EXPECT_EQ(r.exit_code, 3) << r;  // the environment: --out cannot be made
  EXPECT_TRUE(contains(r.err, "--out a_file: cannot create it")) << r;
  EXPECT_EQ(read("a_file"), "x");
}

TEST_F(PaperCli, SourceTreeWithoutPresetsIsNamed) {
  const auto r = run({"paper", "fig3", "--out", "p", "--source-dir", dir().string()});
  EXPECT_EQ(r.exit_code, 3) << r;  // the installation lacks its presets
  EXPECT_TRUE(contains(r.err, "no preset directory")) << r;
}

TEST_F(PaperCli, HelpTeachesTheFiguresAndQuick) {
  const auto r = run({"paper", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r;
  for (const char* s : {"fig1", "fig4", "--quick", "--jobs", "docs/reproduction.md"})
    EXPECT_TRUE(contains(r.out, s)) << s << "\n" << r;
}

}  // namespace
}  // namespace boidloop::cli
