#include "render/montage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/errors.hpp"
#include "render/image_file.hpp"
#include "render/snapshot.hpp"

namespace boidloop::render {

namespace {

int longest_row(const std::vector<MontageRow>& rows) {
  std::size_t n = 0;
  for (const auto& r : rows) n = std::max(n, r.panels.size());
  return static_cast<int>(n);
}

void check_style(const MontageStyle& style) {
  if (style.panel_size <= 0 || style.panel_size > 8192)
    throw std::invalid_argument("montage: panel size " + std::to_string(style.panel_size) +
                                " px must be in [1, 8192]");
  if (style.gap < 0 || style.gap > 1024)
    throw std::invalid_argument("montage: gap " + std::to_string(style.gap) +
                                " px must be in [0, 1024]");
  if (!(style.view_half_width > 0) || !std::isfinite(style.view_half_width))
    throw std::invalid_argument("montage: the view half-width must be finite and > 0");
}

void check_rows(const std::vector<MontageRow>& rows) {
  if (longest_row(rows) == 0) throw std::invalid_argument("montage: no panels to draw");
}

}  // namespace

MontageLayout::MontageLayout(const std::vector<MontageRow>& rows, const MontageStyle& style)
    : rows_(static_cast<int>(rows.size())),
      columns_(longest_row(rows)),
      panel_(style.panel_size),
      gap_(style.gap),
      title_height_(std::max(16, static_cast<int>(std::lround(0.13 * style.panel_size)))) {
  width_ = gap_ + columns_ * (panel_ + gap_);
  height_ = gap_ + rows_ * (title_height_ + panel_ + gap_);
}

PixelRect MontageLayout::panel(int r, int c) const {
  return {static_cast<double>(gap_ + c * (panel_ + gap_)),
          static_cast<double>(gap_ + r * (title_height_ + panel_ + gap_) + title_height_),
          static_cast<double>(panel_), static_cast<double>(panel_)};
}

PixelRect MontageLayout::title_area(int r) const {
  return {0.0, static_cast<double>(gap_ + r * (title_height_ + panel_ + gap_)),
          static_cast<double>(width_), static_cast<double>(title_height_)};
}

namespace {

void show_text(cairo_t* cr, const std::string& text, double x, double top, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_move_to(cr, x, top + fe.ascent);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void draw_panel(cairo_t* cr, const MontagePanel& p, const PixelRect& box,
                const MontageStyle& style) {
  SnapshotStyle snap;
  snap.width = snap.height = style.panel_size;
  snap.view_half_width = style.view_half_width;
  snap.boid_size = style.boid_size;
  snap.springs = style.springs;
  cairo_save(cr);
  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  cairo_clip(cr);
  cairo_translate(cr, box.x, box.y);
  draw(cr, p.state, snap);
  if (!p.value.empty()) {
    const double size = std::max(10.0, 0.075 * style.panel_size);
    cairo_set_source_rgb(cr, 0, 0, 0);
    show_text(cr, p.value, 0.4 * size, 0.3 * size, size, false);
  }
  cairo_restore(cr);
  if (style.frames) {
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, box.x + 0.5, box.y + 0.5, box.w - 1.0, box.h - 1.0);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
}

// The layout of a valid montage; an invalid one cannot be written to `path`.
MontageLayout checked_layout(const std::vector<MontageRow>& rows, const MontageStyle& style,
                             const std::string& path) {
  try {
    check_style(style);
    check_rows(rows);
  } catch (const std::invalid_argument& e) {
    throw EnvironmentError("cannot write " + path + ": " + e.what());
  }
  return MontageLayout(rows, style);
}

}  // namespace

void draw_montage(cairo_t* cr, const std::vector<MontageRow>& rows, const MontageStyle& style) {
  check_style(style);
  check_rows(rows);
  const MontageLayout layout(rows, style);
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, layout.width(), layout.height());
  cairo_fill(cr);
  for (int r = 0; r < layout.rows(); ++r) {
    const MontageRow& row = rows[static_cast<std::size_t>(r)];
    if (!row.title.empty()) {
      const PixelRect band = layout.title_area(r);
      const double size = 0.72 * band.h;
      cairo_set_source_rgb(cr, 0, 0, 0);
      show_text(cr, row.title, layout.panel(r, 0).x + 0.1 * size, band.y + 0.08 * band.h, size,
                true);
    }
    for (std::size_t c = 0; c < row.panels.size(); ++c)
      draw_panel(cr, row.panels[c], layout.panel(r, static_cast<int>(c)), style);
  }
  cairo_restore(cr);
}

void write_montage_png(const std::vector<MontageRow>& rows, const MontageStyle& style,
                       const std::string& path) {
  const MontageLayout layout = checked_layout(rows, style, path);
  write_png_file(
      layout.width(), layout.height(), [&](cairo_t* cr) { draw_montage(cr, rows, style); }, path);
}

void write_montage_svg(const std::vector<MontageRow>& rows, const MontageStyle& style,
                       const std::string& path) {
  const MontageLayout layout = checked_layout(rows, style, path);
  write_svg_file(
      layout.width(), layout.height(), [&](cairo_t* cr) { draw_montage(cr, rows, style); }, path);
}

std::string format_value(double v) {
  char buf[64];
  const double a = std::fabs(v);
  if (!std::isfinite(v))
    std::snprintf(buf, sizeof buf, "%g", v);
  else if (a != 0 && (a < 0.01 || a >= 1e4))
    std::snprintf(buf, sizeof buf, "%.1e", v);
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace boidloop::render
