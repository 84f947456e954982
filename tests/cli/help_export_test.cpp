#include "cli/help_export.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::contains;

class HelpExport : public testing::CliTest {};

constexpr const char* kCommands[] = {"run", "info", "analyze", "render", "sweep", "paper", "view"};

TEST_F(HelpExport, TheManPageHasEveryCommandAndEveryOptionOfRun) {
  const auto r = run({"--man-page"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.out.rfind(".TH BOIDLOOP 1", 0), 0u);
  for (const char* c : kCommands) EXPECT_TRUE(contains(r.out, std::string(".SS ") + c + "\n")) << c;
  const auto help = run({"run", "--help"});
  for (const char* option : {"--set", "--out", "--overwrite", "--restart", "--t-max", "--no-warn",
                             "--memory-limit", "--allow-unstable"}) {
    EXPECT_TRUE(contains(help.out, option)) << option;
    EXPECT_TRUE(contains(r.out, std::string(".B ") + option)) << option;
  }
  EXPECT_TRUE(contains(r.out, ".SH EXIT STATUS"));
  // The build installs the same text.
  EXPECT_EQ(testing::read_file(BOIDLOOP_BUILD_DIR "/share/man/man1/boidloop.1"), r.out);
}

TEST_F(HelpExport, TheManPageFormatsWithoutWarnings) {
  if (std::system("command -v groff > /dev/null 2>&1") != 0) GTEST_SKIP() << "no groff";
  write("boidloop.1", run({"--man-page"}).out);
  const std::string cmd =
      "cd '" + dir().string() + "' && groff -man -Tutf8 -ww -z boidloop.1 2> warnings.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read("warnings.txt"), "");
}

// The completion script, run in bash: the commands after `boidloop`, a command's own options
// after it.
TEST_F(HelpExport, TheBashCompletionCompletesCommandsAndOptions) {
  const auto r = run({"--bash-completion"});
  ASSERT_EQ(r.exit_code, 0) << r;
  write("completion.bash", r.out);
  const auto complete = [&](const std::string& words, int cword) {
    write("try.sh", "source completion.bash\nCOMP_WORDS=(" + words + ")\nCOMP_CWORD=" +
                        std::to_string(cword) + "\n_boidloop\necho \"${COMPREPLY[*]}\"\n");
    const std::string cmd = "cd '" + dir().string() + "' && bash try.sh > reply.txt";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return read("reply.txt");
  };
  EXPECT_EQ(complete("boidloop ru", 1), "run\n");
  EXPECT_EQ(complete("boidloop s", 1), "sweep\n");
  EXPECT_TRUE(contains(complete("boidloop run --t", 2), "--t-max"));
  EXPECT_FALSE(contains(complete("boidloop run --j", 2), "--jobs"));
  EXPECT_TRUE(contains(complete("boidloop sweep --j", 2), "--jobs"));
  EXPECT_EQ(testing::read_file(BOIDLOOP_BUILD_DIR "/share/bash-completion/completions/boidloop"),
            r.out);
}

}  // namespace
}  // namespace boidloop::cli
