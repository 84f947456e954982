#pragma once
// Montages in the layout of the paper's Fig. 1: rows of square snapshots, each row one series with
// its title (the varied parameter) above its left end, each panel with its value (e.g. "1.0e-04")
// in its top-left corner, on a white ground.

#include <cairo.h>

#include <string>
#include <vector>

#include "core/state.hpp"

namespace boidloop::render {

struct MontagePanel {
  State state;
  std::string value;  // drawn in the panel's top-left corner; empty = none
};

struct MontageRow {
  std::string title;  // drawn above the row's first panel; empty = none
  std::vector<MontagePanel> panels;
};

struct MontageStyle {
  int panel_size = 240;          // pixels per square panel (> 0)
  int gap = 6;                   // pixels between panels and around the whole picture (>= 0)
  double view_half_width = 1.3;  // per panel, as SnapshotStyle::view_half_width
  double boid_size = 0.035;      // as SnapshotStyle::boid_size
  bool springs = false;          // as SnapshotStyle::springs
  bool frames = true;            // a thin grey frame around each panel
};

/// A pixel rectangle: left, top, width, height.
struct PixelRect {
  double x = 0, y = 0, w = 0, h = 0;
  bool contains(double px, double py) const {
    return px >= x && px < x + w && py >= y && py < y + h;
  }
};

/// Where everything goes. The grid has as many columns as the longest row; shorter rows are left
/// aligned. Each row is a title band of title_height() pixels above a line of panels.
class MontageLayout {
 public:
  MontageLayout(const std::vector<MontageRow>& rows, const MontageStyle& style);

  int width() const { return width_; }
  int height() const { return height_; }
  int rows() const { return rows_; }
  int columns() const { return columns_; }
  int title_height() const { return title_height_; }

  /// The panel at row `r`, column `c` (the square a snapshot fills).
  PixelRect panel(int r, int c) const;
  /// The band above row `r` that holds its title, as wide as the picture.
  PixelRect title_area(int r) const;

 private:
  int rows_, columns_, panel_, gap_, title_height_, width_, height_;
};

/// Draws the montage onto `cr` with (0, 0) the top-left corner of the picture. Throws
/// std::invalid_argument for no panels at all or a bad style.
void draw_montage(cairo_t* cr, const std::vector<MontageRow>& rows, const MontageStyle& style);

/// Writes the montage as a PNG, atomically (temporary name, then rename); throws
/// std::runtime_error naming the path on failure, leaving no file behind.
void write_montage_png(const std::vector<MontageRow>& rows, const MontageStyle& style,
                       const std::string& path);

/// The same as SVG.
void write_montage_svg(const std::vector<MontageRow>& rows, const MontageStyle& style,
                       const std::string& path);

/// A parameter value as a panel caption: "%.1e" for magnitudes below 0.01 or from 10^4 on
/// ("1.0e-04"), else the shortest of up to 4 significant digits ("0.5", "1.1", "25").
std::string format_value(double v);

}  // namespace boidloop::render
