#include "render/snapshot.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include "render_test_support.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>

namespace boidloop::render {
namespace {

namespace fs = std::filesystem;

constexpr double kCx = 0.3, kCy = -0.2;  // the loop's centre
constexpr int kNodes = 150;

// A loop of radius 1 about (kCx, kCy) and four boids well apart from each other, the loop and the
// centre: heading +x, heading -y, heading along (1, 1), and at rest (which points +x).
State known_state() {
  State s;
  s.resize(4, kNodes);
  for (int i = 0; i < kNodes; ++i) {
    const double a = 2 * std::numbers::pi * i / kNodes;
    s.nx[i] = kCx + std::cos(a);
    s.ny[i] = kCy + std::sin(a);
    s.ux[i] = s.uy[i] = 0;
  }
  const double bx[] = {kCx + 0.5, kCx, kCx - 0.45, kCx};
  const double by[] = {kCy, kCy + 0.5, kCy - 0.3, kCy - 0.5};
  const double bvx[] = {1.0, 0.0, 0.7, 0.0};
  const double bvy[] = {0.0, -2.0, 0.7, 0.0};
  for (int i = 0; i < 4; ++i) s.x[i] = bx[i], s.y[i] = by[i], s.vx[i] = bvx[i], s.vy[i] = bvy[i];
  return s;
}

using testing::dark;
using testing::describe;
using testing::Image;
using testing::navy;
using testing::red;
using testing::Rgb;
using testing::white;

class SnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("boidloop_render_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Pixel coordinates of a world point for an 800 x 800 image of half-width 1.3 about the loop's
  // centre, worked out here rather than through View.
  static double px(double x) { return 400 + (x - kCx) * 800 / 2.6; }
  static double py(double y) { return 400 - (y - kCy) * 800 / 2.6; }

  bool any_tmp_left() const {
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().extension() == ".tmp") return true;
    return false;
  }

  fs::path dir_;
};

TEST_F(SnapshotTest, ViewIsCentredOnTheNodeCentroidWithYUp) {
  const State s = known_state();
  const View v = make_view(s, SnapshotStyle{});
  EXPECT_NEAR(v.cx, kCx, 1e-12);
  EXPECT_NEAR(v.cy, kCy, 1e-12);
  EXPECT_DOUBLE_EQ(v.scale, 800 / 2.6);
  EXPECT_NEAR(v.px(kCx), 400, 1e-9);
  EXPECT_NEAR(v.py(kCy), 400, 1e-9);
  EXPECT_NEAR(v.px(kCx + 1.3), 800, 1e-9);
  EXPECT_NEAR(v.px(kCx - 1.3), 0, 1e-9);
  EXPECT_NEAR(v.py(kCy + 1.3), 0, 1e-9);  // up in the world is up in the picture
  EXPECT_NEAR(v.py(kCy - 1.3), 800, 1e-9);

  SnapshotStyle wide;
  wide.width = 1000;
  wide.height = 500;
  wide.view_half_width = 2;
  const View w = make_view(s, wide);
  EXPECT_DOUBLE_EQ(w.scale, 250);
  EXPECT_NEAR(w.px(kCx + 2), 1000, 1e-9);
  EXPECT_NEAR(w.py(kCy + 1), 0, 1e-9);
}

TEST_F(SnapshotTest, ViewOfAStateWithoutNodesIsCentredOnTheOrigin) {
  State s;
  s.resize(1, 0);
  s.x[0] = 0.5, s.y[0] = 0.5, s.vx[0] = 1, s.vy[0] = 0;
  const View v = make_view(s, SnapshotStyle{});
  EXPECT_EQ(v.cx, 0);
  EXPECT_EQ(v.cy, 0);
  EXPECT_NO_THROW(write_png(s, SnapshotStyle{}, (dir_ / "lonely.png").string()));
}

TEST_F(SnapshotTest, PngShowsBoidsNodesAndBackground) {
  const State s = known_state();
  SnapshotStyle style;
  style.boid_size = 0.15;  // about 46 px, so the shape can be probed
  const fs::path path = dir_ / "frame.png";
  write_png(s, style, path.string());
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(any_tmp_left());

  const Image img(path);
  ASSERT_TRUE(img.ok());
  ASSERT_EQ(img.width(), 800);
  ASSERT_EQ(img.height(), 800);

  // White at the centre, between the boids, in the corners.
  EXPECT_TRUE(white(img.at(400, 400))) << describe(img.at(400, 400));
  EXPECT_TRUE(white(img.at(px(kCx - 0.3), py(kCy + 0.4))));
  EXPECT_TRUE(white(img.at(2, 797)));
  EXPECT_TRUE(white(img.at(797, 2)));

  // Red on every tenth node.
  for (int i = 0; i < kNodes; i += 10) {
    const Rgb c = img.at(px(s.nx[i]), py(s.ny[i]));
    EXPECT_TRUE(red(c)) << "node " << i << ": " << describe(c);
  }

  const double length = style.boid_size;
  for (int b = 0; b < s.n_boids(); ++b) {
    const double speed = std::hypot(s.vx[b], s.vy[b]);
    const double hx = speed > 0 ? s.vx[b] / speed : 1, hy = speed > 0 ? s.vy[b] / speed : 0;
    const double nx = -hy, ny = hx;
    const auto probe = [&](double along, double across) {
      return img.at(px(s.x[b] + length * (along * hx + across * nx)),
                    py(s.y[b] + length * (along * hy + across * ny)));
    };
    EXPECT_TRUE(navy(probe(0, 0))) << "boid " << b << " centroid: " << describe(probe(0, 0));
    EXPECT_TRUE(navy(probe(0.4, 0))) << "boid " << b << " ahead: " << describe(probe(0.4, 0));
    EXPECT_TRUE(navy(probe(-0.25, 0.12))) << "boid " << b << " near a base corner";
    EXPECT_TRUE(white(probe(-0.45, 0))) << "boid " << b << " behind: " << describe(probe(-0.45, 0));
    EXPECT_TRUE(white(probe(0.8, 0))) << "boid " << b << " beyond the tip";
    EXPECT_TRUE(white(probe(0, 0.3))) << "boid " << b << " beside: " << describe(probe(0, 0.3));
    EXPECT_TRUE(white(probe(0, -0.3))) << "boid " << b << " other side";
  }
}

TEST_F(SnapshotTest, DefaultSizedBoidIsVisibleAtItsCentroid) {
  const State s = known_state();
  const fs::path path = dir_ / "default.png";
  write_png(s, SnapshotStyle{}, path.string());
  const Image img(path);
  ASSERT_TRUE(img.ok());
  for (int b = 0; b < s.n_boids(); ++b) {
    const Rgb c = img.at(px(s.x[b]), py(s.y[b]));
    EXPECT_TRUE(navy(c)) << "boid " << b << ": " << describe(c);
  }
}

TEST_F(SnapshotTest, SpringsAreDrawnOnlyWhenAsked) {
  const State s = known_state();
  // The midpoint of the chord between nodes 0 and 1 lies clear of both dots.
  const double mx = px(0.5 * (s.nx[0] + s.nx[1])), my = py(0.5 * (s.ny[0] + s.ny[1]));

  SnapshotStyle style;
  write_png(s, style, (dir_ / "plain.png").string());
  style.springs = true;
  write_png(s, style, (dir_ / "springs.png").string());

  const Image plain(dir_ / "plain.png"), springs(dir_ / "springs.png");
  ASSERT_TRUE(plain.ok());
  ASSERT_TRUE(springs.ok());
  EXPECT_TRUE(white(plain.at(mx, my))) << describe(plain.at(mx, my));
  const Rgb c = springs.at(mx, my);
  EXPECT_FALSE(white(c)) << describe(c);
  EXPECT_NEAR(c.r, c.g, 2);  // grey
  EXPECT_NEAR(c.g, c.b, 2);
  EXPECT_TRUE(red(springs.at(px(s.nx[0]), py(s.ny[0]))));  // dots on top of the lines
}

TEST_F(SnapshotTest, LabelIsDrawnInTheTopLeftCorner) {
  const State s = known_state();
  SnapshotStyle style;
  write_png(s, style, (dir_ / "unlabelled.png").string());
  style.label = "t = 50.0 t_R";
  write_png(s, style, (dir_ / "labelled.png").string());

  const auto dark_pixels = [](const Image& img) {
    int n = 0;
    for (int j = 0; j < 60; ++j)
      for (int i = 0; i < 300; ++i) {
        const Rgb c = img.at(i + 0.5, j + 0.5);
        if (c.r < 128 && c.g < 128 && c.b < 128) ++n;
      }
    return n;
  };
  const Image unlabelled(dir_ / "unlabelled.png"), labelled(dir_ / "labelled.png");
  ASSERT_TRUE(unlabelled.ok());
  ASSERT_TRUE(labelled.ok());
  EXPECT_EQ(dark_pixels(unlabelled), 0);
  EXPECT_GT(dark_pixels(labelled), 20);
}

TEST_F(SnapshotTest, SvgIsXml) {
  const State s = known_state();
  SnapshotStyle style;
  style.springs = true;
  style.label = "t = 1.0 t_R";
  const fs::path path = dir_ / "frame.svg";
  write_svg(s, style, path.string());
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(any_tmp_left());

  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<?xml", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST_F(SnapshotTest, OverwritingLeavesOneWholeFile) {
  const State s = known_state();
  const fs::path path = dir_ / "again.png";
  write_png(s, SnapshotStyle{}, path.string());
  SnapshotStyle small;
  small.width = 200;
  small.height = 100;
  write_png(s, small, path.string());
  EXPECT_FALSE(any_tmp_left());
  const Image img(path);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), 200);
  EXPECT_EQ(img.height(), 100);
}

TEST_F(SnapshotTest, WritingIntoAMissingDirectoryThrowsAndLeavesNothing) {
  const State s = known_state();
  for (const char* name : {"frame.png", "frame.svg"}) {
    const fs::path path = dir_ / "no_such_dir" / name;
    const bool png = fs::path(name).extension() == ".png";
    try {
      if (png)
        write_png(s, SnapshotStyle{}, path.string());
      else
        write_svg(s, SnapshotStyle{}, path.string());
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
  }
  EXPECT_FALSE(fs::exists(dir_ / "no_such_dir"));
  EXPECT_FALSE(any_tmp_left());
}

TEST_F(SnapshotTest, InvalidSizeThrows) {
  const State s = known_state();
  SnapshotStyle style;
  style.width = 0;
  const fs::path path = dir_ / "empty.png";
  EXPECT_THROW(write_png(s, style, path.string()), std::runtime_error);
  EXPECT_THROW(write_svg(s, style, (dir_ / "empty.svg").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace boidloop::render
