#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries_in(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("boidloop_atomic_file_test_" + std::string(info->name()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(AtomicFile, TemporaryNameIsBesideTheTarget) {
  EXPECT_EQ(temporary_name(dir_ / "out.csv"), dir_ / "out.csv.tmp");
  EXPECT_EQ(temporary_name(dir_ / "out.csv").parent_path(), dir_);
}

TEST_F(AtomicFile, WritesTheContentAndLeavesNoTemporary) {
  const fs::path path = dir_ / "out.txt";
  write_file_atomic(path, "hello\n");
  EXPECT_EQ(read_all(path), "hello\n");
  EXPECT_FALSE(fs::exists(temporary_name(path)));
  EXPECT_EQ(entries_in(dir_), 1U);
}

TEST_F(AtomicFile, ReplacesLongerContent) {
  const fs::path path = dir_ / "out.txt";
  write_file_atomic(path, std::string(10000, 'a'));
  write_file_atomic(path, "short");
  EXPECT_EQ(read_all(path), "short");
  EXPECT_FALSE(fs::exists(temporary_name(path)));
  EXPECT_EQ(entries_in(dir_), 1U);
}

TEST_F(AtomicFile, KeepsEveryByte) {
  const fs::path path = dir_ / "bytes.bin";
  std::string content;
  for (int i = 0; i < 256; ++i) content += static_cast<char>(i);
  content.append("\r\n\0end", 6);
  write_file_atomic(path, content);
  EXPECT_EQ(read_all(path), content);
  write_file_atomic(path, "");
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(fs::file_size(path), 0U);
}

TEST_F(AtomicFile, ReplacesAStaleTemporary) {
  const fs::path path = dir_ / "out.txt";
  std::ofstream(temporary_name(path)) << "left over from a crash";
  write_file_atomic(path, "new");
  EXPECT_EQ(read_all(path), "new");
  EXPECT_FALSE(fs::exists(temporary_name(path)));
}

TEST_F(AtomicFile, MissingDirectoryThrowsNamingThePathAndLeavesNothing) {
  const fs::path path = dir_ / "no_such_dir" / "out.txt";
  try {
    write_file_atomic(path, "content");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path.parent_path()));
  EXPECT_EQ(entries_in(dir_), 0U);
}

TEST_F(AtomicFile, FailedCommitRemovesTheTemporaryAndKeepsTheTarget) {
  // Renaming a file onto a non-empty directory fails.
  const fs::path target = dir_ / "target";
  fs::create_directories(target / "inside");
  const fs::path tmp = temporary_name(target);
  std::ofstream(tmp) << "content";
  try {
    commit_file(tmp, target);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    // The reason is the rename's, not that of the clean-up that followed it.
    EXPECT_EQ(std::string(e.what()).find("Success"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_TRUE(fs::is_directory(target / "inside"));
}

}  // namespace
}  // namespace boidloop::io
