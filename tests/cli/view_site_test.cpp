// The files `boidloop view` reads into memory at start: by URL path, with their Content-Type,
// never a file outside the root, and a root too big for a page refused with its name.

#include "cli/view_site.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_support.hpp"
#include "core/errors.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliTest;
using testing::contains;

using ViewSite = CliTest;

TEST_F(ViewSite, FilesAreFoundByTheirUrlPathAndDirectoriesByTheirIndex) {
  write("index.html", "top");
  write("sub/index.html", "sub");
  write("sub/deeper/a.js", "a");
  const Site site = Site::load(dir());
  ASSERT_NE(site.find("/"), nullptr);
  EXPECT_EQ(site.find("/")->bytes, "top");
  EXPECT_EQ(site.find("/index.html")->bytes, "top");
  EXPECT_EQ(site.find("/sub/")->bytes, "sub");
  EXPECT_EQ(site.find("/sub/deeper/a.js")->bytes, "a");
  EXPECT_EQ(site.find("/sub"), nullptr);  // a directory is not a file
}

TEST_F(ViewSite, PathsThatAreNotExactlyAFileFindNothing) {
  write("index.html", "top");
  write("sub/a.js", "a");
  const Site site = Site::load(dir());
  for (const char* path : {"", "index.html", "//index.html", "/sub/../index.html", "/./index.html",
                           "/sub//a.js", "/../index.html", "/INDEX.HTML"})
    EXPECT_EQ(site.find(path), nullptr) << path;
}

TEST_F(ViewSite, TheTypesThePageNeeds) {
  EXPECT_EQ(mime_type("index.html"), "text/html");
  EXPECT_EQ(mime_type("boidloop.js"), "text/javascript");
  EXPECT_EQ(mime_type("style.css"), "text/css");
  EXPECT_EQ(mime_type("presets.json"), "application/json");
  EXPECT_EQ(mime_type("boidloop.wasm"), "application/wasm");
  EXPECT_EQ(mime_type("icon.svg"), "image/svg+xml");
  EXPECT_EQ(mime_type("viewer.png"), "image/png");
  EXPECT_EQ(mime_type("VIEWER.PNG"), "image/png");
  EXPECT_EQ(mime_type("data.bin"), "application/octet-stream");
  EXPECT_EQ(mime_type("README"), "application/octet-stream");
}

TEST_F(ViewSite, HiddenFilesAndDirectoriesAreLeftOut) {
  write("index.html", "top");
  write(".secret", "s");
  write(".git/config", "c");
  const Site site = Site::load(dir());
  EXPECT_EQ(site.find("/.secret"), nullptr);
  EXPECT_EQ(site.find("/.git/config"), nullptr);
  EXPECT_EQ(site.size(), 1u);
}

TEST_F(ViewSite, LinksOutOfTheRootAreSkippedAndNamedLinksInsideAreServed) {
  write("outside.txt", "secret");
  write("root/index.html", "top");
  fs::create_symlink(path("outside.txt"), path("root/out.txt"));
  fs::create_symlink(path("root/index.html"), path("root/alias.html"));
  fs::create_directory_symlink(dir(), path("root/up"));
  const Site site = Site::load(path("root"));
  EXPECT_EQ(site.find("/out.txt"), nullptr);
  EXPECT_EQ(site.find("/up/outside.txt"), nullptr);
  ASSERT_NE(site.find("/alias.html"), nullptr);
  EXPECT_EQ(site.find("/alias.html")->bytes, "top");
  ASSERT_EQ(site.links_outside().size(), 1u);
  EXPECT_EQ(site.links_outside()[0].filename(), "out.txt");
}

TEST_F(ViewSite, AFifoIsSkippedNotReadFrom) {
  write("index.html", "top");
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  const Site site = Site::load(dir());  // reading the FIFO would block here
  EXPECT_EQ(site.find("/pipe"), nullptr);
}

TEST_F(ViewSite, ARootOverTheSizeLimitIsRefusedWithItsName) {
  write("index.html", "top");
  write("huge.bin", "");
  fs::resize_file(path("huge.bin"), kMaxSiteBytes + 1);  // sparse: no disk written
  try {
    Site::load(dir());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "--root " + dir().string())) << e.what();
    EXPECT_TRUE(contains(e.what(), "64 MiB")) << e.what();
    EXPECT_TRUE(contains(e.what(), "huge.bin")) << e.what();
  }
}

TEST_F(ViewSite, ARootOfTooManyFilesIsRefusedWithItsName) {
  for (size_t i = 0; i <= kMaxSiteFiles; ++i) write(std::to_string(i) + ".txt", "x");
  try {
    Site::load(dir());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "--root " + dir().string())) << e.what();
    EXPECT_TRUE(contains(e.what(), "more than " + std::to_string(kMaxSiteFiles) + " files"))
        << e.what();
  }
}

}  // namespace
}  // namespace boidloop::cli
