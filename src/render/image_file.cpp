#include "render/image_file.hpp"

#include <cairo-svg.h>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "render/cairo_handles.hpp"

namespace boidloop::render {

namespace {

[[noreturn]] void fail(const std::string& path, cairo_status_t status) {
  throw EnvironmentError("cannot write " + path + ": " + cairo_status_to_string(status));
}

// Paints onto `surface`; returns the first error met, from the context or the surface.
cairo_status_t paint_on(cairo_surface_t* surface, const Painter& paint) {
  ContextPtr cr(cairo_create(surface));
  paint(cr.get());
  const cairo_status_t status = cairo_status(cr.get());
  if (status != CAIRO_STATUS_SUCCESS) return status;
  return cairo_surface_status(surface);
}

// cairo's stream callback: the bytes go into a std::string, written to the file in one piece.
cairo_status_t append_to(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void write_png_file(int width, int height, const Painter& paint, const std::string& path) {
  if (width <= 0 || height <= 0) fail(path, CAIRO_STATUS_INVALID_SIZE);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  cairo_status_t status = cairo_surface_status(surface.get());
  if (status == CAIRO_STATUS_SUCCESS) status = paint_on(surface.get(), paint);
  if (status != CAIRO_STATUS_SUCCESS) fail(path, status);
  cairo_surface_flush(surface.get());
  std::string bytes;
  status = cairo_surface_write_to_png_stream(surface.get(), append_to, &bytes);
  if (status != CAIRO_STATUS_SUCCESS) fail(path, status);
  io::write_file_atomic(path, bytes);
}

void write_svg_file(int width, int height, const Painter& paint, const std::string& path) {
  if (width <= 0 || height <= 0) fail(path, CAIRO_STATUS_INVALID_SIZE);
  std::string bytes;
  cairo_status_t status;
  {
    // The SVG surface writes as it goes, and its last bytes when finished.
    SurfacePtr surface(cairo_svg_surface_create_for_stream(append_to, &bytes, width, height));
    status = cairo_surface_status(surface.get());
    if (status == CAIRO_STATUS_SUCCESS) {
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
      cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
#endif
      status = paint_on(surface.get(), paint);
      cairo_surface_finish(surface.get());
      if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface.get());
    }
  }
  if (status != CAIRO_STATUS_SUCCESS) fail(path, status);
  io::write_file_atomic(path, bytes);
}

}  // namespace boidloop::render
