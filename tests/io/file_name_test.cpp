#include "io/file_name.hpp"

#include <gtest/gtest.h>

#include <string>

namespace boidloop::io {
namespace {

TEST(LowerExtension, TheLastExtensionInLowerCase) {
  EXPECT_EQ(lower_extension("frame.png"), ".png");
  EXPECT_EQ(lower_extension("runs/a/Frame.PNG"), ".png");
  EXPECT_EQ(lower_extension("movie.tmp.MkV"), ".mkv");
  EXPECT_EQ(lower_extension(std::string("dir.D/file.Svg")), ".svg");
}

TEST(LowerExtension, NoneWhereTheNameHasNoDot) {
  EXPECT_EQ(lower_extension("README"), "");
  EXPECT_EQ(lower_extension("runs.d/"), "");
  EXPECT_EQ(lower_extension(".hidden"), "");
  EXPECT_EQ(lower_extension("name."), ".");
  EXPECT_EQ(lower_extension("trajectory.gsd:12"), ".gsd:12");
}

}  // namespace
}  // namespace boidloop::io
