#pragma once
// Runs the boidloop binary as a child process in a fresh temporary directory per test, capturing
// stdout, stderr and how it ended, and checks on what a run leaves in its output directory.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

extern char** environ;

namespace boidloop::cli::testing {

namespace fs = std::filesystem;

/// How one invocation of the binary ended.
struct CliResult {
  bool exited = false;   // ended through exit(), not a signal
  int exit_code = -1;    // valid when exited
  int signal = 0;        // the terminating signal, or 0
  std::string out, err;  // everything written to stdout and stderr
};

inline std::ostream& operator<<(std::ostream& os, const CliResult& r) {
  os << "exited=" << r.exited << " exit_code=" << r.exit_code << " signal=" << r.signal
     << "\n--- stdout ---\n"
     << r.out.substr(0, 2000) << "\n--- stderr ---\n"
     << r.err.substr(0, 2000);
  return os;
}

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_file(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

inline std::string boidloop_exe() {
  return BOIDLOOP_EXE;
}

/// Starts the binary with `args` in directory `cwd`, stdout and stderr into the files `out_file`
/// and `err_file`; returns its process id, or -1 (and a test failure) when it cannot start.
inline pid_t spawn_binary(const std::vector<std::string>& args, const fs::path& cwd,
                          const fs::path& out_file, const fs::path& err_file) {
  std::vector<std::string> storage;
  storage.reserve(args.size() + 1);
  storage.push_back(boidloop_exe());
  for (const auto& a : args) storage.push_back(a);
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());

  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    ADD_FAILURE() << "posix_spawn " << argv[0] << ": " << std::strerror(rc);
    return -1;
  }
  return pid;
}

/// Runs the binary with `args` in directory `cwd`; stdout and stderr go through files in
/// `capture_dir`, so a large output cannot block the child.
inline CliResult run_binary(const std::vector<std::string>& args, const fs::path& cwd,
                            const fs::path& capture_dir) {
  CliResult r;
  const fs::path out_file = capture_dir / "stdout.txt";
  const fs::path err_file = capture_dir / "stderr.txt";
  const pid_t pid = spawn_binary(args, cwd, out_file, err_file);
  if (pid < 0) return r;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      ADD_FAILURE() << "waitpid: " << std::strerror(errno);
      return r;
    }
  }
  if (WIFEXITED(status)) {
    r.exited = true;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  r.out = read_file(out_file);
  r.err = read_file(err_file);
  std::error_code ec;
  fs::remove(out_file, ec);
  fs::remove(err_file, ec);
  return r;
}

/// The files a finished run writes into its output directory.
inline constexpr std::array<const char*, 7> kOutputFiles{
    "config.toml",    "summary.json",   "timeseries.csv", "final_state.csv",
    "checkpoint.bin", "trajectory.gsd", "final.png"};

/// Names of the output files and temporaries under `dir` (recursively), or none when `dir` does
/// not exist.
inline std::vector<std::string> partial_outputs(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return found;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    bool hit = name.ends_with(".tmp");
    for (const char* f : kOutputFiles) hit = hit || name == f;
    if (hit) found.push_back(it->path().lexically_relative(dir).string());
  }
  return found;
}

inline bool contains(const std::string& haystack, std::string_view needle) {
  return haystack.find(needle) != std::string::npos;
}

/// A fixture with its own temporary directory, which is also the working directory of every run.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ = fs::temp_directory_path() /
           ("boidloop_cli_test_" + name + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(std::random_device{}()));
    fs::create_directories(dir_ / ".capture");
  }

  void TearDown() override {
    std::error_code ec;
    if (!HasFailure() || std::getenv("BOIDLOOP_KEEP_TEST_DIRS") == nullptr)
      fs::remove_all(dir_, ec);
  }

  /// Runs `boidloop args...` inside dir().
  CliResult run(const std::vector<std::string>& args) const {
    return run_binary(args, dir_, dir_ / ".capture");
  }

  const fs::path& dir() const { return dir_; }
  fs::path path(const std::string& name) const { return dir_ / name; }

  /// Writes `text` to dir()/name and returns the path.
  fs::path write(const std::string& name, std::string_view text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    write_file(p, text);
    return p;
  }

  std::string read(const std::string& name) const { return read_file(dir_ / name); }

  nlohmann::json read_json(const std::string& name) const {
    return nlohmann::json::parse(read(name));
  }

 private:
  fs::path dir_;
};

/// A run that was refused as bad input: exit code exactly 2, no signal, every `needle` in stderr,
/// and no output file nor temporary in `out_dir`.
inline void expect_bad_input(const CliResult& r, std::initializer_list<std::string_view> needles,
                             const fs::path& out_dir) {
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.signal, 0) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  for (const auto needle : needles)
    EXPECT_TRUE(contains(r.err, needle)) << "stderr lacks \"" << needle << "\"\n" << r;
  EXPECT_EQ(partial_outputs(out_dir), std::vector<std::string>{}) << "in " << out_dir;
}

/// A run that completed: exit code 0 and all five files in `out_dir`, with no temporaries left.
inline void expect_completed_run(const CliResult& r, const fs::path& out_dir) {
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 0) << r;
  for (const char* f : kOutputFiles) EXPECT_TRUE(fs::is_regular_file(out_dir / f)) << f;
  for (const auto& name : partial_outputs(out_dir))
    EXPECT_FALSE(name.ends_with(".tmp")) << name << " left behind";
}

/// The number of lines of `csv` (after the header) whose first column is `kind`.
inline int count_rows(const std::string& csv, std::string_view kind) {
  std::istringstream in(csv);
  std::string line;
  int n = 0;
  std::getline(in, line);
  while (std::getline(in, line))
    if (line.starts_with(std::string(kind) + ",")) ++n;
  return n;
}

}  // namespace boidloop::cli::testing
