#include "render/montage.hpp"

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
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/snapshot.hpp"

namespace boidloop::render {
namespace {

namespace fs = std::filesystem;

constexpr int kNodes = 30;

// A loop of radius 1 about (cx, cy), nodes far apart at this scale, and one boid heading +x at
// `angle` on a circle of radius 0.5 about the centre: each panel of a test montage puts its boid
// somewhere else.
State panel_state(double cx, double cy, double angle) {
  State s;
  s.resize(1, kNodes);
  for (int i = 0; i < kNodes; ++i) {
    const double a = 2 * std::numbers::pi * i / kNodes;
    s.nx[i] = cx + std::cos(a);
    s.ny[i] = cy + std::sin(a);
    s.ux[i] = s.uy[i] = 0;
  }
  s.x[0] = cx + 0.5 * std::cos(angle);
  s.y[0] = cy + 0.5 * std::sin(angle);
  s.vx[0] = 1;
  s.vy[0] = 0;
  return s;
}

double angle_of(int r, int c) {
  return 2 * std::numbers::pi * (r * 3 + c) / 6.0 + 0.3;
}

std::vector<MontageRow> rows_2x3() {
  std::vector<MontageRow> rows(2);
  rows[0].title = "alpha_bend";
  rows[1].title = "d_align";
  const char* values[2][3] = {{"1.0e-04", "1.0e-03", "1.0e-02"}, {"0.01", "0.1", "1.1"}};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c)
      rows[r].panels.push_back({panel_state(0.1 * c, -0.2 * r, angle_of(r, c)), values[r][c]});
  return rows;
}

MontageStyle test_style() {
  MontageStyle style;
  style.panel_size = 200;
  style.gap = 6;
  style.boid_size = 0.15;  // about 12 px: a boid covers whole pixels
  return style;
}

using testing::dark;
using testing::Image;
using testing::navy;
using testing::red;
using testing::Rgb;
using testing::white;

class Montage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("boidloop_montage_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

  // The pixel of the montage that world point (x, y) of `s` falls on, in panel `box`.
  static std::pair<double, double> to_pixel(const State& s, const MontageStyle& style,
                                            const PixelRect& box, double x, double y) {
    SnapshotStyle snap;
    snap.width = snap.height = style.panel_size;
    snap.view_half_width = style.view_half_width;
    const View v = make_view(s, snap);
    return {box.x + v.px(x), box.y + v.py(y)};
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    return names;
  }

  fs::path dir_;
};

TEST_F(Montage, LayoutOfTwoRowsOfThree) {
  const auto rows = rows_2x3();
  const MontageLayout layout(rows, test_style());
  EXPECT_EQ(layout.rows(), 2);
  EXPECT_EQ(layout.columns(), 3);
  EXPECT_EQ(layout.title_height(), 26);
  EXPECT_EQ(layout.width(), 6 + 3 * (200 + 6));
  EXPECT_EQ(layout.height(), 6 + 2 * (26 + 200 + 6));
  const PixelRect p = layout.panel(1, 2);
  EXPECT_EQ(p.x, 6 + 2 * 206);
  EXPECT_EQ(p.y, 6 + 232 + 26);
  EXPECT_EQ(p.w, 200);
  EXPECT_EQ(p.h, 200);
  const PixelRect t = layout.title_area(1);
  EXPECT_EQ(t.y, 6 + 232);
  EXPECT_EQ(t.h, 26);
  EXPECT_EQ(t.y + t.h, p.y);
}

TEST_F(Montage, PanelsShowTheirOwnStatesAtTheExpectedPlaces) {
  const auto rows = rows_2x3();
  const MontageStyle style = test_style();
  write_montage_png(rows, style, path("m.png").string());
  const Image img(path("m.png"));
  ASSERT_TRUE(img.ok());
  const MontageLayout layout(rows, style);
  EXPECT_EQ(img.width(), layout.width());
  EXPECT_EQ(img.height(), layout.height());

  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      SCOPED_TRACE("panel " + std::to_string(r) + ", " + std::to_string(c));
      const State& s = rows[r].panels[c].state;
      const PixelRect box = layout.panel(r, c);
      // The boid's centroid is navy, inside this panel.
      const auto [bx, by] = to_pixel(s, style, box, s.x[0], s.y[0]);
      EXPECT_TRUE(box.contains(bx, by));
      EXPECT_TRUE(navy(img.at(bx, by)));
      // Where the other panels put their boids, this one is white.
      for (int k = 0; k < 6; ++k) {
        if (k == r * 3 + c) continue;
        const double a = 2 * std::numbers::pi * k / 6.0 + 0.3;
        const double cx = s.nx[0] - 1.0, cy = s.ny[0];
        const auto [ox, oy] =
            to_pixel(s, style, box, cx + 0.5 * std::cos(a), cy + 0.5 * std::sin(a));
        EXPECT_TRUE(white(img.at(ox, oy))) << "other boid " << k;
      }
      // Every node is a red dot.
      for (int i = 0; i < kNodes; i += 5) {
        const auto [nx, ny] = to_pixel(s, style, box, s.nx[i], s.ny[i]);
        EXPECT_TRUE(red(img.at(nx, ny))) << "node " << i;
      }
      // The loop's centre is white, and so is the gap to the right of the panel.
      const auto [cx, cy] = to_pixel(s, style, box, s.nx[0] - 1.0, s.ny[0]);
      EXPECT_TRUE(white(img.at(cx, cy)));
      EXPECT_TRUE(white(img.at(box.x + box.w + 3, box.y + 0.5 * box.h)));
      // The value is dark text in the panel's top-left corner, and the opposite corner is blank.
      const PixelRect value{box.x, box.y, 0.45 * box.w, 0.14 * box.h};
      EXPECT_GT(img.count(value, dark), 20);
      const PixelRect corner{box.x + 0.5 * box.w, box.y + 2, 0.45 * box.w, 0.14 * box.h};
      EXPECT_EQ(img.count(corner, dark), 0);
    }
    // The title is dark text in the band above the row, starting at its left end.
    const PixelRect band = layout.title_area(r);
    EXPECT_GT(img.count({band.x, band.y, 0.5 * band.w, band.h}, dark), 50) << "row " << r;
    EXPECT_EQ(img.count({0.6 * band.w, band.y, 0.4 * band.w, band.h}, dark), 0) << "row " << r;
  }
}

TEST_F(Montage, ShortRowsAreLeftAlignedAndEmptyTitlesLeaveTheBandBlank) {
  auto rows = rows_2x3();
  rows[1].panels.pop_back();
  rows[1].title.clear();
  for (auto& p : rows[1].panels) p.value.clear();
  const MontageStyle style = test_style();
  write_montage_png(rows, style, path("m.png").string());
  const Image img(path("m.png"));
  ASSERT_TRUE(img.ok());
  const MontageLayout layout(rows, style);
  EXPECT_EQ(layout.columns(), 3);
  EXPECT_EQ(img.width(), layout.width());
  EXPECT_EQ(img.count(layout.title_area(1), dark), 0);
  EXPECT_GT(img.count(layout.title_area(0), dark), 50);
  const PixelRect missing = layout.panel(1, 2);
  EXPECT_EQ(img.count(missing, [](Rgb c) { return !white(c); }), 0);
  const PixelRect first = layout.panel(1, 0);
  EXPECT_EQ(img.count({first.x + 2, first.y + 2, 0.45 * first.w, 0.14 * first.h}, dark), 0);
}

TEST_F(Montage, SvgIsWrittenToo) {
  write_montage_svg(rows_2x3(), test_style(), path("m.svg").string());
  std::ifstream in(path("m.svg"));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("width=\"624"), std::string::npos) << text.substr(0, 400);
  EXPECT_EQ(files(), std::vector<std::string>{"m.svg"});
}

TEST_F(Montage, FailuresLeaveNoFile) {
  std::vector<MontageRow> empty{{"title", {}}};
  EXPECT_THROW(write_montage_png(empty, test_style(), path("e.png").string()), std::runtime_error);
  EXPECT_THROW(write_montage_png({}, test_style(), path("e.png").string()), std::runtime_error);
  MontageStyle bad = test_style();
  bad.panel_size = 0;
  EXPECT_THROW(write_montage_png(rows_2x3(), bad, path("e.png").string()), std::runtime_error);
  try {
    write_montage_png(rows_2x3(), test_style(), path("no/such/dir/m.png").string());
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/dir/m.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST(FormatValue, PaperStyleCaptions) {
  EXPECT_EQ(format_value(1e-4), "1.0e-04");
  EXPECT_EQ(format_value(2.5e-3), "2.5e-03");
  EXPECT_EQ(format_value(0.01), "0.01");
  EXPECT_EQ(format_value(0.5), "0.5");
  EXPECT_EQ(format_value(1.1), "1.1");
  EXPECT_EQ(format_value(25), "25");
  EXPECT_EQ(format_value(0), "0");
  EXPECT_EQ(format_value(2e4), "2.0e+04");
  EXPECT_EQ(format_value(-0.2), "-0.2");
}

}  // namespace
}  // namespace boidloop::render
