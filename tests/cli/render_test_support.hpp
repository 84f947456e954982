#pragma once
// What the tests of `boidloop render` share: short runs to draw, the size of a PNG, and checks
// that a refused command leaves no file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli::testing {

// 100 steps, a trajectory frame every 20: frames 0 to 5.
inline constexpr int kFrames = 6;

// Width and height from a PNG's IHDR chunk, or {-1, -1} when it is not a PNG.
inline std::pair<int, int> png_size(const std::string& bytes) {
  static const std::string kMagic = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, kMagic) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {-1, -1};
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (int k = 0; k < 4; ++k) v = v * 256 + static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

inline std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0)
      return fs::path(dir) / name;
  return std::nullopt;
}

inline std::string capture(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe.get())) out += buf;
  return out;
}

class RenderTest : public CliTest {
 protected:
  // A short run into dir()/name with extra --set overrides.
  fs::path make_run(const std::string& name, std::vector<std::string> sets = {}) const {
    std::vector<std::string> args{"run",          "--set",   "t_max=0.5", "--set",
                                  "gsd_every=20", "--quiet", "--out",     path(name).string()};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r;
    return path(name);
  }

  // Every file under dir(), recursively, as paths relative to it.
  std::set<std::string> all_files() const {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir()))
      if (e.is_regular_file() && !e.path().string().starts_with((dir() / ".capture").string()))
        names.insert(e.path().lexically_relative(dir()).string());
    return names;
  }

  // A refused command: exit 2, each needle in stderr, and no file added.
  void expect_refused(const std::vector<std::string>& args,
                      std::initializer_list<std::string> needles) const {
    const auto before = all_files();
    const CliResult r = run(args);
    EXPECT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, 2) << r;
    for (const auto& n : needles) EXPECT_TRUE(contains(r.err, n)) << "no \"" << n << "\"\n" << r;
    EXPECT_EQ(all_files(), before);
  }
};

}  // namespace boidloop::cli::testing
