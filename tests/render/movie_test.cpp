#include "render/movie.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace boidloop::render {
namespace {

namespace fs = std::filesystem;

State loop_state(double turn) {
  State s;
  const int nodes = 40, boids = 12;
  s.resize(boids, nodes);
  for (int i = 0; i < nodes; ++i) {
    const double a = 2 * std::numbers::pi * i / nodes;
    s.nx[i] = std::cos(a);
    s.ny[i] = std::sin(a);
    s.ux[i] = s.uy[i] = 0;
  }
  for (int i = 0; i < boids; ++i) {
    const double a = 2 * std::numbers::pi * i / boids + turn;
    s.x[i] = 0.6 * std::cos(a);
    s.y[i] = 0.6 * std::sin(a);
    s.vx[i] = -std::sin(a);
    s.vy[i] = std::cos(a);
  }
  return s;
}

SnapshotStyle style_of(int w, int h, const std::string& label = "") {
  SnapshotStyle style;
  style.width = w;
  style.height = h;
  style.label = label;
  return style;
}

// The full path of `name` found in PATH, or nothing.
std::optional<fs::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

// Standard output of a shell command.
std::string capture(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  std::array<char, 256> buf;
  while (std::fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  return out;
}

class Movie : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_movie_test_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename() != "encoder.sh") names.push_back(e.path().filename());
    return names;
  }

  // A stand-in encoder: a shell script with `body`.
  std::string fake_encoder(const std::string& body) const {
    const fs::path p = path("encoder.sh");
    std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
    ::chmod(p.c_str(), 0755);
    return p.string();
  }

  fs::path dir_;
};

TEST_F(Movie, TemporaryNameKeepsTheExtension) {
  EXPECT_EQ(movie_temporary_name("runs/a/out.mp4"), "runs/a/out.tmp.mp4");
  EXPECT_EQ(movie_temporary_name("out.mkv"), "out.tmp.mkv");
  EXPECT_TRUE(is_movie_extension("a.mp4"));
  EXPECT_TRUE(is_movie_extension("a.MOV"));
  EXPECT_TRUE(is_movie_extension("a.mkv"));
  EXPECT_FALSE(is_movie_extension("a.gif"));
  EXPECT_FALSE(is_movie_extension("mp4"));
}

TEST_F(Movie, TwoFramesMakeAValidMp4) {
  if (!find_program("ffmpeg") || !find_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg or ffprobe is not installed (scripts/install-deps installs them)";
  const std::string out = path("two.mp4").string();
  {
    MovieWriter movie(out, 160, 120, MovieOptions{.fps = 10});
    movie.add_frame(loop_state(0), style_of(160, 120, "t = 0.0 t_R"));
    movie.add_frame(loop_state(0.3), style_of(160, 120, "t = 0.5 t_R"));
    EXPECT_EQ(movie.frames(), 2);
    movie.finish();
  }
  EXPECT_EQ(files(), std::vector<std::string>{"two.mp4"});
  const std::string probe = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      out + "'");
  EXPECT_EQ(probe, "160,120,2\n");
}

TEST_F(Movie, MissingEncoderIsAClearErrorAndLeavesNoFile) {
  const std::string out = path("none.mp4").string();
  try {
    MovieWriter movie(out, 64, 64, MovieOptions{.ffmpeg = path("no/such/ffmpeg").string()});
    ADD_FAILURE() << "no exception";
  } catch (const MovieError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no/such/ffmpeg"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file"), std::string::npos) << what;
    EXPECT_NE(what.find("none.mp4"), std::string::npos) << what;
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Movie, EncoderThatFailsGivesItsMessagesAndLeavesNoFile) {
  const std::string encoder = fake_encoder(
      "cat > /dev/null\nfor a; do out=\"$a\"; done\necho partial > \"$out\"\n"
      "echo 'boom: no such codec' >&2\nexit 3");
  const std::string out = path("bad.mp4").string();
  MovieWriter movie(out, 64, 64, MovieOptions{.ffmpeg = encoder});
  movie.add_frame(loop_state(0), style_of(64, 64));
  try {
    movie.finish();
    ADD_FAILURE() << "no exception";
  } catch (const MovieError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exit status 3"), std::string::npos) << what;
    EXPECT_NE(what.find("boom: no such codec"), std::string::npos) << what;
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Movie, EncoderThatQuitsEarlyIsAnErrorNotASignal) {
  const std::string encoder = fake_encoder("echo 'gave up' >&2\nexit 1");
  const std::string out = path("quit.mp4").string();
  bool thrown = false;
  try {
    MovieWriter movie(out, 400, 400, MovieOptions{.ffmpeg = encoder});
    for (int k = 0; k < 20; ++k) movie.add_frame(loop_state(0.1 * k), style_of(400, 400));
    movie.finish();
  } catch (const MovieError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find("gave up"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Movie, AbandonedMovieLeavesNoFile) {
  const std::string encoder =
      fake_encoder("for a; do out=\"$a\"; done\necho partial > \"$out\"\ncat > /dev/null");
  {
    MovieWriter movie(path("gone.mp4").string(), 64, 64, MovieOptions{.ffmpeg = encoder});
    movie.add_frame(loop_state(0), style_of(64, 64));
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Movie, BadArgumentsAreRefused) {
  const std::string encoder = fake_encoder("cat > /dev/null");
  const std::string out = path("x.mp4").string();
  const MovieOptions fake{.ffmpeg = encoder};
  EXPECT_THROW(MovieWriter(out, 65, 64, fake), std::invalid_argument);
  EXPECT_THROW(MovieWriter(out, 64, 0, fake), std::invalid_argument);
  EXPECT_THROW(MovieWriter(path("x.gif").string(), 64, 64, fake), std::invalid_argument);
  EXPECT_THROW(MovieWriter(out, 64, 64, MovieOptions{.fps = 0, .ffmpeg = encoder}),
               std::invalid_argument);
  {
    MovieWriter movie(out, 64, 64, fake);
    EXPECT_THROW(movie.add_frame(loop_state(0), style_of(64, 32)), std::invalid_argument);
    EXPECT_THROW(movie.finish(), MovieError);  // no frames
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

}  // namespace
}  // namespace boidloop::render
