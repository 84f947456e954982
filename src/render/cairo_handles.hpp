#pragma once
// Owning handles for cairo objects, and the clean-up of a temporary file that failed: shared by
// every renderer that writes a file.

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <system_error>

namespace boidloop::render {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// Removes `p` if it exists, ignoring errors (a failed write's temporary).
inline void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

}  // namespace boidloop::render
