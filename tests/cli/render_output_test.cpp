// What the forms of `boidloop render` share on the way out (render_output): labels, the snapshot
// style and the output's directory.

#include "cli/render_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "cli/cli_test_support.hpp"
#include "core/errors.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;

TEST(TimeLabel, OneDecimalUnlessMoreAreNeeded) {
  EXPECT_EQ(time_label(12.5), "t = 12.5 t_R");
  EXPECT_EQ(time_label(0), "t = 0.0 t_R");
  EXPECT_EQ(time_label(50), "t = 50.0 t_R");
  EXPECT_EQ(time_label(0.05), "t = 0.05 t_R");
  EXPECT_EQ(time_label(0.125), "t = 0.125 t_R");
  EXPECT_EQ(time_label(0.1 + 0.2), "t = 0.3 t_R");
  EXPECT_EQ(time_label(NAN), "");
}

TEST(PictureLabel, NoneThenTheGivenOneThenTheTime) {
  RenderOptions o;
  EXPECT_EQ(picture_label(o, 2.5), "t = 2.5 t_R");
  o.label = "d_align = 1.1";
  EXPECT_EQ(picture_label(o, 2.5), "d_align = 1.1");
  o.label.reset();
  o.no_label = true;
  EXPECT_EQ(picture_label(o, 2.5), "");
}

TEST(SnapshotStyle, SizeViewAndSpringsFromTheOptions) {
  RenderOptions o;
  render::SnapshotStyle s = snapshot_style(o, 720);
  EXPECT_EQ(s.width, 720);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(s.view_half_width, 1.3);
  EXPECT_FALSE(s.springs);
  EXPECT_EQ(s.label, "");
  o.size = 64;
  o.view = 2;
  o.springs = true;
  s = snapshot_style(o, 720);
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 64);
  EXPECT_EQ(s.view_half_width, 2.0);
  EXPECT_TRUE(s.springs);
}

class MakeParentDirectory : public testing::CliTest {};

TEST_F(MakeParentDirectory, CreatesEveryLevelOrSaysWhyNot) {
  make_parent_directory(path("a/b/c.png"));
  EXPECT_TRUE(fs::is_directory(path("a/b")));
  make_parent_directory(path("a/b/d.png"));  // there already
  make_parent_directory("here.png");         // no directory to make
  testing::write_file(path("file"), "x");
  EXPECT_THROW(make_parent_directory(path("file/sub/e.png")), EnvironmentError);
}

}  // namespace
}  // namespace boidloop::cli
