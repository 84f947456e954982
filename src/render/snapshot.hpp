#pragma once
// Pictures of one State in the style of the paper's Fig. 1: boids as navy triangles pointing along
// their velocities, boundary nodes as red dots, on a white ground centred on the node centroid.

#include <cairo.h>

#include <string>

#include "core/state.hpp"

namespace boidloop::render {

struct SnapshotStyle {
  int width = 800, height = 800;  // pixels
  double view_half_width = 1.3;   // half the visible width in units of R (> 0); view centred on the
                                  // node centroid
  double boid_size = 0.035;       // triangle length in R
  bool springs = false;           // draw the loop's springs as thin lines
  std::string label;              // text in the top-left corner (e.g. "t = 50.0 t_R"), empty = none
};

/// Maps a world point to pixel coordinates for a given state (centre = node centroid, y up).
/// `scale` is pixels per unit R; pixel (0, 0) is the top-left corner of the image.
struct View {
  double cx, cy, scale, width, height;
  double px(double x) const;
  double py(double y) const;
};

/// The view of `s` under `style`: the node centroid (the origin when there are no nodes) at the
/// image centre, 2 * view_half_width across the image's width.
View make_view(const State& s, const SnapshotStyle& style);

/// Draws the paper's Fig. 1 style on a cairo context: white background, each boid a navy (#000080)
/// isosceles triangle whose narrowest vertex points along its velocity (a boid with zero velocity
/// points +x), nodes as red (#ff0000) dots of radius ~0.012 R (at least 1.5 px), springs as thin
/// grey lines when asked, the label in black sans-serif. Points that are not finite are skipped.
void draw(cairo_t* cr, const State& s, const SnapshotStyle& style);

/// Writes a PNG atomically (temporary name then rename); throws std::runtime_error naming the path
/// and cairo's status on failure, leaving no file behind.
void write_png(const State& s, const SnapshotStyle& style, const std::string& path);

/// Writes an SVG the same way.
void write_svg(const State& s, const SnapshotStyle& style, const std::string& path);

}  // namespace boidloop::render
