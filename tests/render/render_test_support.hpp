#pragma once
// Reading back rendered pictures: pixel colours of a PNG, and the colours the renderers draw.

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "render/montage.hpp"

namespace boidloop::render::testing {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
};

inline bool navy(Rgb c) {
  return c.b > 100 && c.r < 80 && c.g < 80 && c.b - c.r > 50;
}
inline bool red(Rgb c) {
  return c.r > 200 && c.g < 60 && c.b < 60;
}
inline bool white(Rgb c) {
  return c.r > 245 && c.g > 245 && c.b > 245;
}
inline bool dark(Rgb c) {
  return c.r < 100 && c.g < 100 && c.b < 100;
}

class Image {
 public:
  explicit Image(const fs::path& png)
      : surface_(cairo_image_surface_create_from_png(png.c_str())) {}
  ~Image() { cairo_surface_destroy(surface_); }
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }

  // The pixel whose square [i, i + 1) x [j, j + 1) holds the point (px, py).
  Rgb at(double px, double py) const {
    const int i = static_cast<int>(std::floor(px)), j = static_cast<int>(std::floor(py));
    EXPECT_TRUE(i >= 0 && i < width() && j >= 0 && j < height()) << i << ", " << j;
    if (i < 0 || i >= width() || j < 0 || j >= height()) return {-1, -1, -1};
    cairo_surface_flush(surface_);
    const unsigned char* row =
        cairo_image_surface_get_data(surface_) + j * cairo_image_surface_get_stride(surface_);
    std::uint32_t p;
    std::memcpy(&p, row + 4 * i, sizeof p);
    return {static_cast<int>((p >> 16) & 0xff), static_cast<int>((p >> 8) & 0xff),
            static_cast<int>(p & 0xff)};
  }

  // How many pixels of the rectangle r pass `test`.
  template <class Test>
  int count(const PixelRect& r, Test test) const {
    int n = 0;
    for (int j = static_cast<int>(r.y); j < static_cast<int>(r.y + r.h); ++j)
      for (int i = static_cast<int>(r.x); i < static_cast<int>(r.x + r.w); ++i)
        n += test(at(i + 0.5, j + 0.5)) ? 1 : 0;
    return n;
  }

 private:
  cairo_surface_t* surface_;
};

inline std::string describe(Rgb c) {
  return "rgb(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) +
         ")";
}

}  // namespace boidloop::render::testing
