// One sweep at a time per directory: a second lock is refused with the holder's process id, and
// the lock is free again once its holder is gone.

#include "sweep/sweep_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "io/config.hpp"

namespace boidloop::sweep {
namespace {

namespace fs = std::filesystem;

class SweepLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_sweep_lock_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SweepLockTest, SecondLockIsRefusedWithTheHolder) {
  const SweepLock first(dir_);
  try {
    const SweepLock second(dir_);
    FAIL() << "two locks on one directory";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--out " + dir_.string() + ": another sweep (process " +
                     std::to_string(::getpid()) + ") is writing there"),
              std::string::npos)
        << m;
  }
}

TEST_F(SweepLockTest, FreeAgainOnceReleased) {
  { const SweepLock first(dir_); }
  EXPECT_NO_THROW(SweepLock again(dir_));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "sweep.lock"));
}

TEST_F(SweepLockTest, FreeAgainWhenTheHolderIsKilled) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const SweepLock held(dir_);
    (void)!::write(ready[1], "x", 1);
    ::pause();  // until killed
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THROW(SweepLock busy(dir_), InputError);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_NO_THROW(SweepLock free_again(dir_));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_F(SweepLockTest, MissingDirectoryIsNamed) {
  try {
    const SweepLock lock(dir_ / "absent");
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("absent/sweep.lock"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace boidloop::sweep
