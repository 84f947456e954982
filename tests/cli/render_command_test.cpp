// `boidloop render` as a user sees it: snapshots, montages and movies of short runs, and the
// messages and exit codes for bad input.

#include "cli/render_command.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::CliTest;
using testing::contains;

// 100 steps, a trajectory frame every 20: frames 0 to 5.
constexpr int kFrames = 6;

// Width and height from a PNG's IHDR chunk, or {-1, -1} when it is not a PNG.
std::pair<int, int> png_size(const std::string& bytes) {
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

std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0)
      return fs::path(dir) / name;
  return std::nullopt;
}

std::string capture(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe.get())) out += buf;
  return out;
}

class RenderCommand : public CliTest {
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

TEST(TimeLabel, OneDecimalUnlessMoreAreNeeded) {
  EXPECT_EQ(time_label(12.5), "t = 12.5 t_R");
  EXPECT_EQ(time_label(0), "t = 0.0 t_R");
  EXPECT_EQ(time_label(50), "t = 50.0 t_R");
  EXPECT_EQ(time_label(0.05), "t = 0.05 t_R");
  EXPECT_EQ(time_label(0.125), "t = 0.125 t_R");
  EXPECT_EQ(time_label(0.1 + 0.2), "t = 0.3 t_R");
  EXPECT_EQ(time_label(NAN), "");
}

TEST_F(RenderCommand, SnapshotOfTheLastFrameByDefault) {
  const fs::path r = make_run("r");
  const CliResult res = run({"render", r.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  const std::string name = "frame_" + std::to_string(kFrames - 1) + ".png";
  EXPECT_TRUE(contains(res.err, name)) << res;
  EXPECT_EQ(png_size(testing::read_file(r / name)), std::make_pair(800, 800));
  for (const auto& f : all_files()) EXPECT_FALSE(f.ends_with(".tmp")) << f;
}

TEST_F(RenderCommand, PngAndSvgOfChosenFrames) {
  const fs::path r = make_run("r");
  CliResult res = run({"render", r.string(), "--frame", "2", "--out", path("f2.png").string(),
                       "--size", "300", "--springs", "--quiet"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_EQ(res.err, "");
  EXPECT_EQ(png_size(read("f2.png")), std::make_pair(300, 300));

  res = run({"render", (r / "trajectory.gsd:-2").string(), "--out", path("f.svg").string(),
             "--label", "hello"});
  EXPECT_EQ(res.exit_code, 0) << res;
  const std::string svg = read("f.svg");
  EXPECT_TRUE(contains(svg, "<svg")) << svg.substr(0, 200);

  res = run({"render", (r / "final_state.csv").string(), "--no-label", "-q"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_EQ(png_size(testing::read_file(r / "final_state.png")), std::make_pair(800, 800));
}

TEST_F(RenderCommand, BadInputIsRefusedNamingIt) {
  const fs::path r = make_run("r");
  const std::string gsd = (r / "trajectory.gsd").string();
  expect_refused({"render", r.string(), "--frame", "99"}, {"trajectory.gsd", "99", "6 frames"});
  expect_refused({"render", gsd + ":-7"}, {"trajectory.gsd", "-7"});
  expect_refused({"render", gsd + ":1", "--frame", "2"}, {"trajectory.gsd", "twice"});
  expect_refused({"render", r.string(), "--out", path("x.jpg").string()}, {"x.jpg", ".jpg"});
  expect_refused({"render", path("missing").string()}, {"missing", "no such file"});
  expect_refused({"render", (r / "config.toml").string()}, {"config.toml", "not a run"});
  expect_refused({"render", (r / "final_state.csv").string(), "--frame", "3"},
                 {"final_state.csv", "one state"});
  expect_refused({"render", r.string(), r.string()}, {"--montage"});
  expect_refused({"render", r.string(), "--fps", "5"}, {"--fps", "--movie"});
  expect_refused({"render", r.string(), "--label", "a", "--no-label"}, {"--no-label"});
}

TEST_F(RenderCommand, MontageOfTwoRuns) {
  const fs::path a = make_run("a", {"d_align=0.5"});
  const fs::path b = make_run("b", {"d_align=0.1"});
  CliResult res = run({"render", "--montage", path("m.png").string(), "--value-key", "d_align",
                       "--sort", a.string(), b.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  // 240 px panels, 6 px gaps, a 31 px title band: 6 + 2 * 246 by 6 + 31 + 240 + 6.
  EXPECT_EQ(png_size(read("m.png")), std::make_pair(498, 283));
  EXPECT_TRUE(contains(res.err, "1 x 2 panels")) << res;

  res = run({"render", "--montage", path("rows.png").string(), "--size", "100", "--row", "d_align",
             a.string(), b.string(), "--row", "other runs", b.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  // 100 px panels, a 16 px band: 6 + 2 * 106 by 6 + 2 * (16 + 100 + 6).
  EXPECT_EQ(png_size(read("rows.png")), std::make_pair(218, 250));

  res = run({"render", "--montage", path("cols.svg").string(), "--columns", "1", a.string(),
             b.string(), "-q"});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_TRUE(contains(read("cols.svg"), "<svg"));
  for (const auto& f : all_files()) EXPECT_FALSE(f.ends_with(".tmp")) << f;
}

TEST_F(RenderCommand, MontageBadInput) {
  const fs::path a = make_run("a");
  expect_refused(
      {"render", "--montage", path("m.png").string(), "--value-key", "d_algin", a.string()},
      {"d_algin", "did you mean 'd_align'"});
  expect_refused({"render", "--montage", path("m.jpg").string(), a.string()}, {"m.jpg"});
  expect_refused({"render", "--montage", path("m.png").string()}, {"no INPUTs"});
  expect_refused({"render", "--montage", path("m.png").string(), a.string(), path("x").string()},
                 {"x", "no such file"});
  expect_refused({"render", "--montage", path("m.png").string(), "--sort", a.string()}, {"--sort"});
}

TEST_F(RenderCommand, MovieOfARun) {
  if (!find_program("ffmpeg") || !find_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg or ffprobe is not installed (scripts/install-deps installs them)";
  const fs::path r = make_run("r");
  const CliResult res = run(
      {"render", "--movie", path("m.mp4").string(), "--size", "128", "--fps", "10", r.string()});
  EXPECT_EQ(res.exit_code, 0) << res;
  EXPECT_TRUE(contains(res.err, "6 frames")) << res;
  const std::string probe = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      path("m.mp4").string() + "'");
  EXPECT_EQ(probe, "128,128,6\n");

  const CliResult every = run({"render", "--movie", path("e.mkv").string(), "--size", "64",
                               "--every", "2", "-q", (r / "trajectory.gsd").string()});
  EXPECT_EQ(every.exit_code, 0) << every;
  const std::string probe2 = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      path("e.mkv").string() + "'");
  EXPECT_EQ(probe2, "64,64,3\n");
  for (const auto& f : all_files()) EXPECT_FALSE(f.find(".tmp.") != std::string::npos) << f;
}

TEST_F(RenderCommand, MovieWithoutFfmpegFailsCleanly) {
  const fs::path r = make_run("r");
  const auto before = all_files();
  const CliResult res = run({"render", "--movie", path("m.mp4").string(), "--ffmpeg",
                             path("no/ffmpeg").string(), r.string()});
  EXPECT_TRUE(res.exited) << res;
  EXPECT_EQ(res.exit_code, 1) << res;
  EXPECT_TRUE(contains(res.err, "no/ffmpeg")) << res;
  EXPECT_TRUE(contains(res.err, "m.mp4")) << res;
  EXPECT_EQ(all_files(), before);
}

TEST_F(RenderCommand, MovieBadInput) {
  const fs::path r = make_run("r");
  expect_refused({"render", "--movie", path("m.mp4").string(), "--size", "101", r.string()},
                 {"101", "even"});
  expect_refused({"render", "--movie", path("m.gif").string(), r.string()}, {"m.gif"});
  expect_refused({"render", "--movie", path("m.mp4").string(), (r / "final_state.csv").string()},
                 {"final_state.csv", "trajectory"});
  expect_refused({"render", "--movie", path("m.mp4").string(), "--frame", "2", r.string()},
                 {"--frame"});
}

TEST_F(RenderCommand, HelpShowsTheThreeForms) {
  const CliResult res = run({"render", "--help"});
  EXPECT_EQ(res.exit_code, 0) << res;
  for (const char* s : {"--montage", "--row", "--columns", "--value-key", "--movie", "--fps",
                        "--every", "--frame", "--springs", "Examples:"})
    EXPECT_TRUE(contains(res.out, s)) << s;
}

}  // namespace
}  // namespace boidloop::cli
