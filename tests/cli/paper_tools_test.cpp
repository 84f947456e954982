#include "cli/paper_tools.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

std::string check_error(const PaperTools& t) {
  try {
    check_paper_tools(t);
  } catch (const PaperError& e) {
    return e.what();
  }
  return "";
}

using PaperTools_ = CliTest;

TEST_F(PaperTools_, SourceTreeOverridesTheBuiltInOne) {
  const PaperTools t = find_paper_tools(dir().string());
  EXPECT_EQ(t.presets(), dir() / "configs" / "paper");
  EXPECT_EQ(t.scripts(), dir() / "scripts" / "paper");
  if (std::getenv("BOIDLOOP_PYTHON") == nullptr) {
    EXPECT_EQ(t.python, "/usr/bin/python3");
  }
  if (std::getenv("BOIDLOOP_SOURCE_DIR") == nullptr) {
    EXPECT_EQ(find_paper_tools("").source_dir, std::filesystem::path(BOIDLOOP_SOURCE_DIR));
  }
}

TEST_F(PaperTools_, TheBuiltInTreeHasEverything) {
  EXPECT_EQ(check_error(find_paper_tools(BOIDLOOP_SOURCE_DIR)), "");
}

TEST_F(PaperTools_, MissingPresetsScriptsOrPythonAreNamed) {
  PaperTools t = find_paper_tools(dir().string());
  std::string e = check_error(t);
  EXPECT_TRUE(contains(e, "no preset directory " + t.presets().string())) << e;
  EXPECT_TRUE(contains(e, "--source-dir")) << e;
  std::filesystem::create_directories(t.presets());
  e = check_error(t);
  EXPECT_TRUE(contains(e, "no plotting scripts in " + t.scripts().string())) << e;
  std::filesystem::create_directories(t.scripts());
  t.python = (dir() / "no-python").string();
  e = check_error(t);
  EXPECT_TRUE(contains(e, "python " + t.python + " is missing")) << e;
  // A python without matplotlib: /bin/false stands in for it (it exits 1 for any arguments).
  t.python = "/bin/false";
  e = check_error(t);
  EXPECT_TRUE(contains(e, "cannot import matplotlib")) << e;
  EXPECT_TRUE(contains(e, "python3-matplotlib")) << e;
}

TEST_F(PaperTools_, FailedOrMissingScriptIsNamed) {
  PaperTools t = find_paper_tools(dir().string());
  write("scripts/paper/fails.py", "raise SystemExit(3)\n");
  try {
    run_plot_script(t, "fails.py", {});
    FAIL() << "no throw";
  } catch (const PaperError& e) {
    EXPECT_TRUE(contains(e.what(), "fails.py failed (exit status 3)")) << e.what();
  }
  EXPECT_THROW(run_plot_script(t, "none.py", {}), PaperError);
  write("scripts/paper/ok.py", "import sys\nopen(sys.argv[1], 'w').write('x')\n");
  run_plot_script(t, "ok.py", {path("made").string()});
  EXPECT_EQ(testing::read_file(path("made")), "x");
}

}  // namespace
}  // namespace boidloop::cli
