#include "io/staged_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

#include "core/errors.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

class StagedDirTest : public testing::TempDirTest {
 protected:
  static void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::set<std::string> names() const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.insert(e.path().filename().string());
    return out;
  }
  static bool run_file(const std::string& name) { return name == "a" || name == "b"; }
};

TEST_F(StagedDirTest, FilesAppearAtTheTargetOnlyOnCommit) {
  const fs::path target = dir_ / "run";
  StagedDir stage(target, Existing::nothing, "--out run");
  EXPECT_EQ(stage.path(), staging_name(target, ::getpid()));
  write(stage.path() / "a", "1");
  EXPECT_FALSE(fs::exists(target));
  stage.commit();
  EXPECT_EQ(read(target / "a"), "1");
  EXPECT_EQ(names(), std::set<std::string>{"run"});
}

TEST_F(StagedDirTest, AnUncommittedStageLeavesNothing) {
  const fs::path target = dir_ / "run";
  {
    StagedDir stage(target, Existing::nothing, "--out run");
    write(stage.path() / "a", "1");
  }
  EXPECT_TRUE(names().empty());
}

TEST_F(StagedDirTest, AnEmptyDirectoryIsTakenAndAFullOneRefused) {
  fs::create_directories(dir_ / "empty");
  {
    StagedDir stage(dir_ / "empty", Existing::nothing, "--out empty");
    write(stage.path() / "a", "1");
    stage.commit();
  }
  EXPECT_EQ(read(dir_ / "empty" / "a"), "1");
  try {
    StagedDir again(dir_ / "empty", Existing::nothing, "--out empty");
    FAIL() << "a directory with files was taken";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "--out empty: holds files already (a)"));
    EXPECT_TRUE(Contains(e.what(), "--overwrite"));
  }
  EXPECT_EQ(names(), std::set<std::string>{"empty"});
}

TEST_F(StagedDirTest, ReplacesWholeAndOnlyOnCommit) {
  const fs::path target = dir_ / "run";
  fs::create_directories(target);
  write(target / "a", "old");
  write(target / "b", "old");
  StagedDir stage(target, Existing::replace, "--out run", run_file);
  write(stage.path() / "a", "new");
  EXPECT_EQ(read(target / "a"), "old");
  stage.commit();
  EXPECT_EQ(read(target / "a"), "new");
  EXPECT_FALSE(fs::exists(target / "b"));  // nothing of the old run stays beside the new
  EXPECT_EQ(names(), std::set<std::string>{"run"});
}

TEST_F(StagedDirTest, ReplacesOnlyWhatItMay) {
  const fs::path target = dir_ / "run";
  fs::create_directories(target / "sub");
  write(target / "a", "old");
  EXPECT_THROW(StagedDir(target, Existing::replace, "--out run", run_file), InputError);
  fs::remove(target / "sub");
  write(target / "notes.txt", "mine");
  try {
    StagedDir stage(target, Existing::replace, "--out run", run_file);
    FAIL() << "a foreign file was to be replaced";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "holds notes.txt, which is not a file of a run"));
  }
  // A link named like a run's file is not one either.
  fs::remove(target / "notes.txt");
  write(dir_ / "victim", "precious");
  fs::create_symlink(dir_ / "victim", target / "b");
  EXPECT_THROW(StagedDir(target, Existing::replace, "--out run", run_file), InputError);
  EXPECT_EQ(read(dir_ / "victim"), "precious");
}

TEST_F(StagedDirTest, RefusesLinksFilesAndDots) {
  fs::create_directories(dir_ / "real");
  fs::create_directory_symlink(dir_ / "real", dir_ / "link");
  EXPECT_THROW(StagedDir(dir_ / "link", Existing::replace, "--out link", run_file), InputError);
  write(dir_ / "file", "x");
  EXPECT_THROW(StagedDir(dir_ / "file", Existing::nothing, "--out file"), InputError);
  EXPECT_THROW(StagedDir(dir_ / ".", Existing::nothing, "--out ."), InputError);
  EXPECT_THROW(StagedDir(dir_ / "..", Existing::nothing, "--out .."), InputError);
}

TEST_F(StagedDirTest, ATrailingSlashNamesTheSameDirectory) {
  StagedDir stage(dir_.string() + "/run/", Existing::nothing, "--out run/");
  EXPECT_EQ(stage.target(), dir_ / "run");
  stage.commit();
  EXPECT_TRUE(fs::is_directory(dir_ / "run"));
}

TEST_F(StagedDirTest, AParentThatCannotBeMadeIsTheEnvironments) {
  write(dir_ / "file", "x");
  EXPECT_THROW(StagedDir(dir_ / "file" / "run", Existing::nothing, "--out file/run"),
               EnvironmentError);
}

TEST_F(StagedDirTest, StagingNamesAreKnownByTheirTarget) {
  EXPECT_TRUE(is_staging_of("p0000-r0.staging-123", "p0000-r0"));
  EXPECT_FALSE(is_staging_of("p0000-r0.staging-", "p0000-r0"));
  EXPECT_FALSE(is_staging_of("p0000-r0.staging-12x", "p0000-r0"));
  EXPECT_FALSE(is_staging_of("p0000-r1.staging-123", "p0000-r0"));
  EXPECT_FALSE(is_staging_of("p0000-r0", "p0000-r0"));
  EXPECT_EQ(staging_name(fs::path("runs") / "a", 77), fs::path("runs") / "a.staging-77");
}

}  // namespace
}  // namespace boidloop::io
