#include "cli/render_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/errors.hpp"

namespace boidloop::cli {

namespace fs = std::filesystem;

std::string time_label(double t) {
  if (!std::isfinite(t)) return "";
  char buf[64];
  for (int digits = 1; digits <= 3; ++digits) {
    std::snprintf(buf, sizeof buf, "t = %.*f t_R", digits, t);
    const double scale = std::pow(10.0, digits);
    if (std::fabs(std::round(t * scale) - t * scale) < 1e-6 * std::max(1.0, std::fabs(t * scale)))
      break;
  }
  return buf;
}

std::string picture_label(const RenderOptions& o, double t) {
  if (o.no_label) return "";
  if (o.label) return *o.label;
  return time_label(t);
}

render::SnapshotStyle snapshot_style(const RenderOptions& o, int default_size) {
  render::SnapshotStyle style;
  style.width = style.height = o.size.value_or(default_size);
  style.view_half_width = o.view;
  style.springs = o.springs;
  return style;
}

void make_parent_directory(const fs::path& out) {
  if (out.parent_path().empty()) return;
  std::error_code ec;
  fs::create_directories(out.parent_path(), ec);
  if (ec) throw EnvironmentError(out.string() + ": cannot create its directory: " + ec.message());
}

void say(const RenderOptions& o, const std::string& what) {
  if (!o.quiet) std::fprintf(stderr, "boidloop: %s\n", what.c_str());
}

}  // namespace boidloop::cli
