// The INPUT of `boidloop render` (render_input): what a run directory, a FILE.gsd[:FRAME] or a
// state CSV names, and the state and time read from it.

#include "cli/render_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/cli_test_support.hpp"
#include "io/gsd.hpp"
#include "io/state_csv.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::contains;

// 2 boids and 6 nodes, all coordinates depending on k; step 10 k.
State make_state(int k) {
  State s;
  s.resize(2, 6);
  for (int i = 0; i < 2; ++i) s.x[i] = 0.1 * k + i, s.y[i] = -0.5 * i, s.vx[i] = 1, s.vy[i] = k;
  for (int i = 0; i < 6; ++i) s.nx[i] = std::cos(i + k), s.ny[i] = std::sin(i), s.ux[i] = 0.25 * i;
  s.step = 10 * k;
  return s;
}

// The message of what `f` throws; "" (and a failure) when it throws nothing.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

class RenderInputTest : public testing::CliTest {
 protected:
  // A trajectory of `frames` frames (state k at time 0.5 k) at dir()/name.
  fs::path trajectory(const std::string& name, int frames) const {
    const fs::path p = path(name);
    fs::create_directories(p.parent_path());
    io::GsdWriter w(p.string());
    for (int k = 0; k < frames; ++k) w.write_frame(make_state(k), 0.5 * k);
    return p;
  }
  fs::path state_csv(const std::string& name, int k) const {
    return write(name, io::state_to_csv(make_state(k)));
  }
};

TEST_F(RenderInputTest, ARunDirectoryIsItsTrajectoryElseItsFinalState) {
  const fs::path run = path("run");
  state_csv("run/final_state.csv", 0);
  RenderInput in = find_render_input(run.string());
  EXPECT_EQ(in.arg, run.string());
  EXPECT_FALSE(in.gsd);
  EXPECT_EQ(in.file, run / "final_state.csv");
  EXPECT_EQ(in.run_dir, run);
  EXPECT_FALSE(in.spec_frame);

  trajectory("run/trajectory.gsd", 2);
  in = find_render_input(run.string());
  EXPECT_TRUE(in.gsd);
  EXPECT_EQ(in.file, run / "trajectory.gsd");
  EXPECT_EQ(in.run_dir, run);
}

TEST_F(RenderInputTest, AFileAndItsFrame) {
  const fs::path gsd = trajectory("d/T.GSD", 3);
  RenderInput in = find_render_input(gsd.string() + ":-2");
  EXPECT_TRUE(in.gsd);
  EXPECT_EQ(in.file, gsd);
  EXPECT_EQ(in.run_dir, path("d"));
  EXPECT_EQ(in.spec_frame, std::optional<std::int64_t>(-2));

  in = find_render_input(gsd.string());
  EXPECT_FALSE(in.spec_frame);

  const fs::path csv = state_csv("d/s.csv", 0);
  in = find_render_input(csv.string());
  EXPECT_FALSE(in.gsd);
  EXPECT_EQ(in.file, csv);
}

TEST_F(RenderInputTest, RefusesWhatItCannotDraw) {
  const std::string missing = path("missing.gsd").string();
  EXPECT_TRUE(contains(error_of([&] { find_render_input(missing); }), "no such file"));
  fs::create_directories(path("empty"));
  EXPECT_TRUE(contains(error_of([&] { find_render_input(path("empty").string()); }),
                       "not a run directory (no trajectory.gsd nor final_state.csv)"));
  const fs::path toml = write("c.toml", "a = 1\n");
  EXPECT_TRUE(contains(error_of([&] { find_render_input(toml.string()); }),
                       "not a run directory, a trajectory (.gsd) or a state CSV (.csv)"));
  const fs::path gsd = trajectory("t.gsd", 1);
  EXPECT_THROW(find_render_input(gsd.string() + ":"), io::FormatError);
}

TEST_F(RenderInputTest, TheFrameOfATrajectory) {
  const fs::path gsd = trajectory("t.gsd", 3);
  const RenderInput in = find_render_input(gsd.string());
  Picture p = read_picture(in, std::nullopt);
  EXPECT_EQ(p.frame, 2);
  EXPECT_EQ(p.time, 1.0);
  EXPECT_EQ(p.state, make_state(2));
  p = read_picture(in, 0);
  EXPECT_EQ(p.frame, 0);
  EXPECT_EQ(p.state, make_state(0));
  p = read_picture(in, -2);
  EXPECT_EQ(p.frame, 1);

  const RenderInput at1 = find_render_input(gsd.string() + ":1");
  EXPECT_EQ(read_picture(at1, std::nullopt).state, make_state(1));
  EXPECT_TRUE(contains(error_of([&] { read_picture(at1, 1); }), "the frame is given twice"));
  EXPECT_TRUE(contains(error_of([&] { read_picture(in, 3); }), "3 frames"));

  const fs::path empty = trajectory("empty.gsd", 0);
  EXPECT_TRUE(contains(error_of([&] { read_picture(find_render_input(empty.string()), {}); }),
                       "the trajectory is empty"));
}

TEST_F(RenderInputTest, AStateCsvWithTheTimeOfItsRun) {
  const RenderInput loose = find_render_input(state_csv("s.csv", 1).string());
  Picture p = read_picture(loose, std::nullopt);
  EXPECT_EQ(p.frame, -1);
  EXPECT_TRUE(std::isnan(p.time));
  State want = make_state(1);
  want.step = 0;  // a CSV holds no step
  EXPECT_EQ(p.state, want);
  EXPECT_EQ(read_picture(loose, 0).state, want);
  EXPECT_EQ(read_picture(loose, -1).state, want);
  EXPECT_TRUE(contains(error_of([&] { read_picture(loose, 3); }), "a state CSV holds one state"));

  state_csv("run/final_state.csv", 1);
  write("run/summary.json", R"({"t": 12.5, "params": {}})");
  EXPECT_EQ(read_picture(find_render_input(path("run").string()), std::nullopt).time, 12.5);
  // The time is a run's: a CSV of another name beside the summary has none.
  const RenderInput other = find_render_input(state_csv("run/other.csv", 1).string());
  EXPECT_TRUE(std::isnan(read_picture(other, std::nullopt).time));
}

TEST_F(RenderInputTest, SummaryOnlyWhenItIsAJsonObject) {
  EXPECT_FALSE(read_summary(path("none")));
  write("a/summary.json", "{\"t\": 3}");
  ASSERT_TRUE(read_summary(path("a")));
  EXPECT_EQ((*read_summary(path("a")))["t"], 3);
  write("b/summary.json", "{\"t\": ");
  EXPECT_FALSE(read_summary(path("b")));
  write("c/summary.json", "[1, 2]");
  EXPECT_FALSE(read_summary(path("c")));
}

}  // namespace
}  // namespace boidloop::cli
