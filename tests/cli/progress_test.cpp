// The progress bar's line and format_duration, and when the bar draws at all.

#include "cli/progress.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

namespace boidloop::cli {
namespace {

TEST(FormatDuration, Seconds) {
  EXPECT_EQ(format_duration(0), "0.0s");
  EXPECT_EQ(format_duration(0.04), "0.0s");
  EXPECT_EQ(format_duration(1.25), "1.2s");  // 1.25 is exact: round half to even
  EXPECT_EQ(format_duration(12.34), "12.3s");
  EXPECT_EQ(format_duration(59.9), "59.9s");
  EXPECT_EQ(format_duration(59.96), "1m00s");  // not "60.0s"
  EXPECT_EQ(format_duration(-0.0), "0.0s");
}

TEST(FormatDuration, Minutes) {
  EXPECT_EQ(format_duration(60), "1m00s");
  EXPECT_EQ(format_duration(61.9), "1m02s");  // rounded to the second
  EXPECT_EQ(format_duration(187), "3m07s");
  EXPECT_EQ(format_duration(600), "10m00s");
  EXPECT_EQ(format_duration(3599.4), "59m59s");
  EXPECT_EQ(format_duration(3599.9), "1h00m");
}

TEST(FormatDuration, Hours) {
  EXPECT_EQ(format_duration(3600), "1h00m");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(3 * 3600 + 59 * 60 + 59), "3h59m");
  EXPECT_EQ(format_duration(100 * 3600.0), "100h00m");
  EXPECT_EQ(format_duration(1e12), ">3y");  // no integer overflow
}

TEST(FormatDuration, UnknownForNegativeOrNonFinite) {
  EXPECT_EQ(format_duration(-1), "?");
  EXPECT_EQ(format_duration(-1e-9), "?");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::quiet_NaN()), "?");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(format_duration(-std::numeric_limits<double>::infinity()), "?");
}

TEST(ProgressLine, AtTheStart) {
  EXPECT_EQ(ProgressBar::line(0, 100, 0.0, "steps", 10),
            "[..........]   0%  0/100 steps  0.0s elapsed  0 steps/s  ? left");
}

TEST(ProgressLine, Halfway) {
  EXPECT_EQ(ProgressBar::line(50, 100, 10.0, "steps", 10),
            "[#####.....]  50%  50/100 steps  10.0s elapsed  5 steps/s  10.0s left");
}

TEST(ProgressLine, Done) {
  EXPECT_EQ(ProgressBar::line(100, 100, 20.0, "steps", 10),
            "[##########] 100%  100/100 steps  20.0s elapsed  5 steps/s  0.0s left");
}

TEST(ProgressLine, PartialCellsRoundDown) {
  EXPECT_EQ(ProgressBar::line(1, 3, 1.0, "samples", 6),
            "[##....]  33%  1/3 samples  1.0s elapsed  1 samples/s  2.0s left");
  EXPECT_EQ(ProgressBar::line(2, 3, 1.0, "samples", 6),
            "[####..]  67%  2/3 samples  1.0s elapsed  2 samples/s  0.5s left");
}

TEST(ProgressLine, DefaultWidthIsThirty) {
  EXPECT_EQ(ProgressBar::line(3, 10, 1.5, "steps"),
            "[#########.....................]  30%  3/10 steps  1.5s elapsed  2 steps/s  3.5s "
            "left");
}

TEST(ProgressLine, MinutesAndRates) {
  EXPECT_EQ(ProgressBar::line(500000, 1000000, 600.0, "steps", 20),
            "[##########..........]  50%  500000/1000000 steps  10m00s elapsed  833 steps/s  "
            "10m00s left");
  EXPECT_EQ(ProgressBar::line(1000, 10000, 4.0, "steps", 10),
            "[#.........]  10%  1000/10000 steps  4.0s elapsed  250 steps/s  36.0s left");
}

TEST(ProgressLine, ZeroTotalIsFull) {
  EXPECT_EQ(ProgressBar::line(0, 0, 0.0, "steps", 4),
            "[####] 100%  0/0 steps  0.0s elapsed  0 steps/s  ? left");
}

TEST(ProgressLine, OverrunKeepsTheBarWidth) {
  const std::string l = ProgressBar::line(30, 10, 1.0, "steps", 8);
  EXPECT_EQ(l, "[########] 300%  30/10 steps  1.0s elapsed  30 steps/s  ? left");
}

TEST(ProgressLine, BarWidthFollowsTheArgument) {
  for (const int width : {1, 5, 30, 60}) {
    const std::string l = ProgressBar::line(1, 2, 1.0, "steps", width);
    ASSERT_GE(l.size(), static_cast<std::size_t>(width + 2));
    EXPECT_EQ(l.front(), '[');
    EXPECT_EQ(l[static_cast<std::size_t>(width) + 1], ']') << l;
    EXPECT_EQ(l.substr(1, static_cast<std::size_t>(width / 2)),
              std::string(static_cast<std::size_t>(width / 2), '#'));
  }
}

// ---- Drawing ----

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(ProgressBarDrawing, NothingOnAFileThatIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(10, "steps", true, f);
    bar.update(5);
    std::this_thread::sleep_for(std::chrono::milliseconds(210));
    bar.update(6);
    bar.finish(10);
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(ProgressBarDrawing, NothingWhenDisabled) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(10, "steps", false, f);
    bar.update(5);
    bar.finish(10);
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

// A pseudo-terminal in raw mode, so that what is written arrives unchanged on the master side.
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return;
    const char* name = ptsname(master_);
    if (name == nullptr) return;
    const int slave = open(name, O_RDWR | O_NOCTTY);
    if (slave < 0) return;
    termios t{};
    if (tcgetattr(slave, &t) == 0) {
      cfmakeraw(&t);
      tcsetattr(slave, TCSANOW, &t);
    }
    slave_ = fdopen(slave, "w");
    if (slave_ == nullptr) close(slave);
  }
  ~PseudoTerminal() {
    if (slave_ != nullptr) std::fclose(slave_);
    if (master_ >= 0) close(master_);
  }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  std::FILE* slave() const { return slave_; }

  // What has arrived so far, waiting up to `first_ms` for the first byte.
  std::string drain(int first_ms = 500) const {
    std::string s;
    pollfd p{master_, POLLIN, 0};
    int timeout_ms = first_ms;
    while (poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0) {
      char buf[512];
      const ssize_t n = read(master_, buf, sizeof buf);
      if (n <= 0) break;
      s.append(buf, static_cast<std::size_t>(n));
      timeout_ms = 50;
    }
    return s;
  }

 private:
  int master_ = -1;
  std::FILE* slave_ = nullptr;
};

TEST(ProgressBarDrawing, DrawsOnATerminal) {
  PseudoTerminal pty;
  if (pty.slave() == nullptr) GTEST_SKIP() << "no pseudo-terminal available";
  ProgressBar bar(10, "steps", true, pty.slave());
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  bar.update(5);
  const std::string drawn = pty.drain();
  EXPECT_TRUE(drawn.starts_with("\r[###############...............]  50%  5/10 steps")) << drawn;
  EXPECT_TRUE(drawn.ends_with("\033[K")) << drawn;

  bar.update(6);  // within 0.2 s of the last draw: skipped
  bar.finish(10);
  const std::string last = pty.drain();
  EXPECT_TRUE(last.starts_with("\r[##############################] 100%  10/10 steps")) << last;
  EXPECT_TRUE(last.ends_with("\033[K\n")) << last;
  EXPECT_EQ(last.find("6/10"), std::string::npos) << last;
}

TEST(ProgressBarDrawing, UpdatesAreThrottled) {
  PseudoTerminal pty;
  if (pty.slave() == nullptr) GTEST_SKIP() << "no pseudo-terminal available";
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar(100, "steps", true, pty.slave());
  for (int i = 1; i <= 50; ++i) bar.update(i);
  const bool fast = std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(150);
  const std::string drawn = pty.drain(20);
  if (fast) {
    EXPECT_EQ(drawn, "") << "drew within the first 0.2 s";
  }
  EXPECT_LE(std::count(drawn.begin(), drawn.end(), '\r'), 1) << drawn;
}

TEST(ProgressBarDrawing, DisabledDrawsNothingEvenOnATerminal) {
  PseudoTerminal pty;
  if (pty.slave() == nullptr) GTEST_SKIP() << "no pseudo-terminal available";
  {
    ProgressBar bar(10, "steps", false, pty.slave());
    std::this_thread::sleep_for(std::chrono::milliseconds(210));
    bar.update(5);
    bar.finish(10);
  }
  EXPECT_EQ(pty.drain(), "");
}

}  // namespace
}  // namespace boidloop::cli
