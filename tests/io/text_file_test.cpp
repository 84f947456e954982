#include "io/text_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "io/config.hpp"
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

}  // namespace
}  // namespace boidloop::io
