#include "io/dir_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

using DirLockTest = testing::TempDirTest;

TEST_F(DirLockTest, ASecondHolderIsRefusedWithTheFirstsProcessId) {
  const DirLock first(dir_ / ".run.lock", "--out run", "run", true);
  try {
    const DirLock second(dir_ / ".run.lock", "--out run", "run", true);
    FAIL() << "two holders";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "--out run: another run (process " + std::to_string(::getpid()) +
                                       ") is writing there"));
  }
  EXPECT_TRUE(fs::exists(dir_ / ".run.lock"));  // the refused one removed nothing
}

TEST_F(DirLockTest, ARemovableLockGoesWithItsHolderAndAKeptOneStays) {
  { const DirLock run(dir_ / ".run.lock", "--out run", "run", true); }
  EXPECT_FALSE(fs::exists(dir_ / ".run.lock"));
  { const DirLock sweep(dir_ / "sweep.lock", "--out s", "sweep", false); }
  EXPECT_TRUE(fs::exists(dir_ / "sweep.lock"));
  EXPECT_NO_THROW(DirLock again(dir_ / "sweep.lock", "--out s", "sweep", false));
}

TEST_F(DirLockTest, AKilledHoldersLockIsFree) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const DirLock held(dir_ / ".run.lock", "--out run", "run", true);
    (void)!::write(ready[1], "x", 1);
    ::pause();
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THROW(DirLock busy(dir_ / ".run.lock", "--out run", "run", true), InputError);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_NO_THROW(DirLock mine(dir_ / ".run.lock", "--out run", "run", true));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_F(DirLockTest, NeverFollowsALinkAtItsName) {
  fs::create_symlink(dir_ / "victim", dir_ / ".run.lock");
  EXPECT_THROW(DirLock lock(dir_ / ".run.lock", "--out run", "run", true), EnvironmentError);
  EXPECT_FALSE(fs::exists(dir_ / "victim"));
}

TEST_F(DirLockTest, AMissingDirectoryIsTheEnvironments) {
  EXPECT_THROW(DirLock lock(dir_ / "absent" / ".run.lock", "--out run", "run", true),
               EnvironmentError);
}

}  // namespace
}  // namespace boidloop::io
