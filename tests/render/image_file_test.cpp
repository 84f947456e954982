#include "render/image_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "io/io_test_support.hpp"
#include "render_test_support.hpp"

namespace boidloop::render {
namespace {

namespace fs = std::filesystem;
using testing::Image;

// Red left half, white right half.
void halves(cairo_t* cr) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 1, 0, 0);
  cairo_rectangle(cr, 0, 0, 20, 30);
  cairo_fill(cr);
}

class ImageFile : public io::testing::TempDirTest {
 protected:
  // Only the file named: no temporary is left beside it.
  void expect_only(const fs::path& file) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_EQ(e.path(), file);
      ++n;
    }
    EXPECT_EQ(n, fs::exists(file) ? 1 : 0);
  }
};

TEST_F(ImageFile, PngHoldsWhatWasPaintedAtItsSize) {
  const fs::path png = dir_ / "a.png";
  write_png_file(40, 30, halves, png.string());
  const Image image(png);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 40);
  EXPECT_EQ(image.height(), 30);
  EXPECT_TRUE(testing::red(image.at(5, 15)));
  EXPECT_TRUE(testing::white(image.at(35, 15)));
  expect_only(png);
}

TEST_F(ImageFile, SvgIsInPixelsOfItsSize) {
  const fs::path svg = dir_ / "a.svg";
  write_svg_file(40, 30, halves, svg.string());
  std::ifstream in(svg);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("width=\"40"), std::string::npos) << text.substr(0, 300);
  EXPECT_NE(text.find("height=\"30"), std::string::npos) << text.substr(0, 300);
  expect_only(svg);
}

TEST_F(ImageFile, AnEmptySizeIsRefusedAndWritesNothing) {
  const fs::path png = dir_ / "a.png";
  EXPECT_THROW(write_png_file(0, 30, halves, png.string()), EnvironmentError);
  EXPECT_THROW(write_svg_file(40, -1, halves, (dir_ / "a.svg").string()), EnvironmentError);
  expect_only(png);
}

TEST_F(ImageFile, AFailedWriteNamesThePathAndKeepsTheOldFile) {
  const fs::path png = dir_ / "a.png";
  write_png_file(40, 30, halves, png.string());
  const auto before = fs::file_size(png);
  const std::string missing = (dir_ / "no" / "b.png").string();
  try {
    write_png_file(40, 30, halves, missing);
    ADD_FAILURE() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + missing), std::string::npos) << e.what();
  }
  // A painter that fails leaves the file it would have replaced as it was.
  EXPECT_THROW(write_png_file(
                   40, 30, [](cairo_t* cr) { cairo_set_dash(cr, nullptr, -1, 0); }, png.string()),
               EnvironmentError);
  EXPECT_EQ(fs::file_size(png), before);
  expect_only(png);
}

}  // namespace
}  // namespace boidloop::render
