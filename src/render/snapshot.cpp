#include "render/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/observables.hpp"
#include "render/image_file.hpp"

namespace boidloop::render {

double View::px(double x) const {
  return 0.5 * width + (x - cx) * scale;
}
double View::py(double y) const {
  return 0.5 * height - (y - cy) * scale;
}

View make_view(const State& s, const SnapshotStyle& style) {
  View v{};
  if (s.n_nodes() > 0) node_centroid(s, v.cx, v.cy);
  v.width = style.width;
  v.height = style.height;
  v.scale = 0.5 * style.width / style.view_half_width;
  return v;
}

namespace {

// Fractions of the boid's length: the base's width, and where the centroid sits from the base.
constexpr double kBaseWidth = 0.45;
constexpr double kTipAhead = 2.0 / 3.0;    // centroid to tip
constexpr double kBaseBehind = 1.0 / 3.0;  // centroid to base
constexpr double kNodeRadius = 0.012;      // in R
constexpr double kMinNodeRadiusPx = 1.5;
constexpr double kSpringWidth = 0.003;  // in R
constexpr double kMinSpringWidthPx = 0.75;

bool finite(double a, double b) {
  return std::isfinite(a) && std::isfinite(b);
}

void add_springs(cairo_t* cr, const State& s, const View& v) {
  const int n = s.n_nodes();
  if (n < 2) return;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (!finite(s.nx[i], s.ny[i]) || !finite(s.nx[j], s.ny[j])) continue;
    cairo_move_to(cr, v.px(s.nx[i]), v.py(s.ny[i]));
    cairo_line_to(cr, v.px(s.nx[j]), v.py(s.ny[j]));
  }
}

void add_boids(cairo_t* cr, const State& s, const View& v, double length_px) {
  const double half_base = 0.5 * kBaseWidth * length_px;
  for (int i = 0; i < s.n_boids(); ++i) {
    if (!finite(s.x[i], s.y[i])) continue;
    // Heading in pixel space (y down); a boid at rest, or with a velocity that is not finite,
    // points +x.
    double hx = 1, hy = 0;
    const double speed = std::hypot(s.vx[i], s.vy[i]);
    if (speed > 0 && std::isfinite(speed)) hx = s.vx[i] / speed, hy = -s.vy[i] / speed;
    const double cx = v.px(s.x[i]), cy = v.py(s.y[i]);
    const double bx = cx - kBaseBehind * length_px * hx, by = cy - kBaseBehind * length_px * hy;
    cairo_move_to(cr, cx + kTipAhead * length_px * hx, cy + kTipAhead * length_px * hy);
    cairo_line_to(cr, bx - half_base * hy, by + half_base * hx);
    cairo_line_to(cr, bx + half_base * hy, by - half_base * hx);
    cairo_close_path(cr);
  }
}

void add_nodes(cairo_t* cr, const State& s, const View& v, double radius_px) {
  for (int i = 0; i < s.n_nodes(); ++i) {
    if (!finite(s.nx[i], s.ny[i])) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, v.px(s.nx[i]), v.py(s.ny[i]), radius_px, 0, 2 * std::numbers::pi);
  }
}

void add_label(cairo_t* cr, const std::string& label, double height_px) {
  const double size = std::max(10.0, 0.03 * height_px);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  const double margin = 0.5 * size;
  cairo_move_to(cr, margin, margin + fe.ascent);
  cairo_show_text(cr, label.c_str());
}

}  // namespace

void draw(cairo_t* cr, const State& s, const SnapshotStyle& style) {
  const View v = make_view(s, style);
  cairo_save(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  if (style.springs) {
    cairo_new_path(cr);
    add_springs(cr, s, v);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, std::max(kMinSpringWidthPx, kSpringWidth * v.scale));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }

  cairo_new_path(cr);
  add_boids(cr, s, v, style.boid_size * v.scale);
  cairo_set_source_rgb(cr, 0, 0, 128.0 / 255.0);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_fill(cr);

  cairo_new_path(cr);
  add_nodes(cr, s, v, std::max(kMinNodeRadiusPx, kNodeRadius * v.scale));
  cairo_set_source_rgb(cr, 1, 0, 0);
  cairo_fill(cr);

  if (!style.label.empty()) {
    cairo_new_path(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    add_label(cr, style.label, style.height);
  }

  cairo_new_path(cr);
  cairo_restore(cr);
}

void write_png(const State& s, const SnapshotStyle& style, const std::string& path) {
  write_png_file(
      style.width, style.height, [&](cairo_t* cr) { draw(cr, s, style); }, path);
}

void write_svg(const State& s, const SnapshotStyle& style, const std::string& path) {
  write_svg_file(
      style.width, style.height, [&](cairo_t* cr) { draw(cr, s, style); }, path);
}

}  // namespace boidloop::render
