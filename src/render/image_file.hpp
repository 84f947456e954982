#pragma once
// A drawing written to a PNG or SVG file: drawn in memory, then written whole through a temporary
// renamed into place (io/atomic_file), with one message for every failure. Shared by the snapshot
// and the montage.

#include <cairo.h>

#include <functional>
#include <string>

namespace boidloop::render {

/// Paints a whole picture onto a cairo context of the file's size.
using Painter = std::function<void(cairo_t*)>;

/// Writes width x height pixels painted by `paint` to `path` as PNG (RGB, no alpha). Throws
/// EnvironmentError "cannot write PATH: why" when the size is not positive, cairo fails or the
/// file cannot be written; `path` is then left as it was.
void write_png_file(int width, int height, const Painter& paint, const std::string& path);

/// The same as SVG, in pixel units.
void write_svg_file(int width, int height, const Painter& paint, const std::string& path);

}  // namespace boidloop::render
