#include "io/text_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/params.hpp"
#include "io/config.hpp"
#include "io/state_csv.hpp"
#include "io_test_support.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

class TextFile : public testing::TempDirTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
};

TEST_F(TextFile, ReadsEveryByte) {
  const std::string text("a = 1\n\0b\r\n", 10);
  const TextOrError r = try_read_text(write("x.toml", text), "config file");
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.text, text);
}

TEST_F(TextFile, AMissingFileNamesThePathAndTheReason) {
  const std::string path = (dir_ / "none.toml").string();
  const TextOrError r = try_read_text(path, "config file");
  EXPECT_TRUE(Contains(r.error, "cannot read '" + path + "'"));
  EXPECT_TRUE(Contains(r.error, "No such file"));
  EXPECT_EQ(r.text, "");
}

TEST_F(TextFile, ADirectoryIsNamedAsTheKindItShouldBe) {
  const TextOrError r = try_read_text(dir_.string(), "state CSV");
  EXPECT_TRUE(Contains(r.error, "it is a directory, not a state CSV"));
}

TEST_F(TextFile, ReadTextThrowsTheErrorTypeAsked) {
  const std::string path = (dir_ / "none.toml").string();
  EXPECT_THROW(read_text<ConfigError>(path, "config file"), ConfigError);
  EXPECT_THROW(read_text(path, "config file"), InputError);
  EXPECT_EQ(read_text(write("y.toml", "dt = 0.001\n"), "config file"), "dt = 0.001\n");
}

TEST_F(TextFile, AnUnreadableFileSaysSo) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const std::string path = write("locked.toml", "dt = 0.001\n");
  fs::permissions(path, fs::perms::none);
  EXPECT_TRUE(Contains(try_read_text(path, "config file").error, "Permission denied"));
}

// /dev/zero was read until memory ran out, and a FIFO blocked the reader until written to: only a
// regular file is read, and anything else is refused at once, naming it.
TEST_F(TextFile, OnlyARegularFileIsRead) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(try_read_text("/dev/zero", "config file").error,
            "cannot read '/dev/zero': it is a character device, not a config file (only regular "
            "files are read)");
  EXPECT_TRUE(Contains(try_read_text("/dev/null", "state file").error,
                       "cannot read '/dev/null': it is a character device, not a state file"));
  const std::string fifo = (dir_ / "fifo.toml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(Contains(try_read_text(fifo, "config file").error,
                       "cannot read '" + fifo + "': it is a FIFO (named pipe), not a config file"));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

// The size is checked before anything is reserved; the message names the file, size and limit.
TEST_F(TextFile, AFileOverItsLimitIsRefused) {
  const std::string big = write("big.toml", "dt = 0.001\n");
  fs::resize_file(big, kTextLimit + 1);  // sparse: no disk
  EXPECT_EQ(try_read_text(big, "config file").error,
            "cannot read '" + big +
                "': 16777217 bytes (16.0 MiB), more than the 16 MiB a config file may have");
  const std::string ten = write("ten.csv", "0123456789");
  EXPECT_EQ(try_read_text(ten, "state file", 10).text, "0123456789");
  EXPECT_TRUE(Contains(try_read_text(ten, "state file", 9).error,
                       "10 bytes, more than the 9 bytes a state file may have"));
}

// A file that grows while it is read is read up to its limit and no further: /proc files say
// they are empty and then give more.
TEST_F(TextFile, ReadingStopsAtTheLimitWhenTheFileGrows) {
  const TextOrError r = try_read_text("/proc/self/status", "config file", 16);
  EXPECT_EQ(r.text, "");
  EXPECT_EQ(r.error,
            "cannot read '/proc/self/status': it grew past the 16 bytes a config file may have "
            "while it was read");
  EXPECT_FALSE(try_read_text("/proc/self/status", "config file").text.empty());
}

TEST_F(TextFile, ABinaryFileIsNamedForWhatItIs) {
  const std::string png = write("x.toml", std::string("\x89PNG\r\n\x1a\n", 8) + "rest");
  EXPECT_EQ(try_read_text(png, "config file").error,
            "cannot read '" + png + "': not a config file: it is a PNG image");
  const std::string big_png =
      write("y.csv", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100000, 'x'));
  EXPECT_TRUE(Contains(try_read_text(big_png, "state file").error, "it is a PNG image"));
}

TEST(QuoteValue, ShortValuesWholeLongOnesCutWithTheirLength) {
  EXPECT_EQ(quote_value("abc"), "'abc'");
  EXPECT_EQ(quote_value(""), "''");
  EXPECT_EQ(quote_value("a\nb\x1b[31m"), "'a\\x0ab\\x1b[31m'");
  const std::string huge(10 * 1024 * 1024, '7');
  const std::string q = quote_value(huge);
  EXPECT_EQ(q, "'" + std::string(kQuoteLimit, '7') + "...' (10485760 bytes)");
  // Not inside a UTF-8 sequence: "é" is two bytes.
  std::string accents;
  for (int i = 0; i < 60; ++i) accents += "\xc3\xa9";
  EXPECT_EQ(quote_value(accents, 5), "'\xc3\xa9\xc3\xa9...' (120 bytes)");
}

TEST(DescribeSize, WholeUnitsOrBytesWithTheUnit) {
  EXPECT_EQ(describe_size(0), "0 bytes");
  EXPECT_EQ(describe_size(1), "1 byte");
  EXPECT_EQ(describe_size(1023), "1023 bytes");
  EXPECT_EQ(describe_size(kKiB), "1 KiB");
  EXPECT_EQ(describe_size(16 * kMiB), "16 MiB");
  EXPECT_EQ(describe_size(4 * kGiB), "4 GiB");
  EXPECT_EQ(describe_size(kTiB), "1 TiB");
  EXPECT_EQ(describe_size(3 * kTiB * kKiB), "3072 TiB");
  EXPECT_EQ(describe_size(kStateCsvLimit), "2560001024 bytes (2.4 GiB)");
  EXPECT_EQ(describe_size(1536), "1536 bytes (1.5 KiB)");
}

// The limits of io/input_limits.hpp follow the key table and the CSV writer.
TEST(InputLimits, FollowTheKeyTableAndTheWriters) {
  EXPECT_EQ(static_cast<double>(kMaxParticles),
            find_key("n_boids")->max + find_key("n_nodes")->max);
  State s;
  s.resize(1, 5);
  for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.nx, &s.ny, &s.ux, &s.uy})
    for (double& d : *v) d = -1.2345678901234567e-300;
  const std::string csv = state_to_csv(s);
  std::size_t longest = 0;
  for (std::size_t pos = 0, end = 0; (end = csv.find('\n', pos)) != std::string::npos;
       pos = end + 1)
    longest = std::max(longest, end - pos + 2);  // with CRLF
  EXPECT_LE(longest, kStateCsvRowBytes);
  EXPECT_GE(kCheckpointLimit, kTextLimit + 32 * kMaxParticles);
}

}  // namespace
}  // namespace boidloop::io
