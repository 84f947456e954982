#include "cli/memory_limit.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/memory_estimate.hpp"

namespace boidloop::cli {

namespace {

// The first number of the line of /proc/meminfo that starts with `key`, in bytes.
std::optional<double> meminfo(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream fields(line.substr(key.size()));
    double kib = 0;
    if (fields >> kib) return kib * 1024;
  }
  return std::nullopt;
}

// The first line of a control-group file as a number ("max" and errors: nothing).
std::optional<double> cgroup_number(const std::string& path) {
  std::ifstream in(path);
  double v = 0;
  if (in >> v) return v;
  return std::nullopt;
}

}  // namespace

std::optional<double> parse_size(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  for (char& ch : unit) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  if (scale == 0 || !std::isfinite(v) || v <= 0) return std::nullopt;
  return v * scale;
}

std::optional<double> available_memory() {
  std::optional<double> free = meminfo("MemAvailable:");
  const auto max = cgroup_number("/sys/fs/cgroup/memory.max");
  const auto current = cgroup_number("/sys/fs/cgroup/memory.current");
  if (max && current) {
    const double room = std::max(0.0, *max - *current);
    free = free ? std::min(*free, room) : room;
  }
  return free;
}

void add_memory_limit_option(CLI::App& cmd, std::string& limit) {
  cmd.add_option("--memory-limit", limit,
                 "refuse a run estimated to need more memory than SIZE (e.g. 8G, 500M; default: "
                 "what this machine has available)")
      ->type_name("SIZE");
}

void check_memory(const Params& p, int runs_at_once, const std::string& limit) {
  std::optional<double> bytes;
  std::string source = "this machine has available";
  if (!limit.empty()) {
    bytes = parse_size(limit);
    if (!bytes)
      throw InputError("--memory-limit " + clip_text(limit) +
                       ": not a size; write it as 8G, 500M, 64K or a number of bytes");
    source = "--memory-limit allows";
  } else {
    bytes = available_memory();
  }
  if (!bytes) return;
  const MemoryEstimate e = estimate_memory(p);
  const double need = e.total() * runs_at_once;
  if (need <= *bytes) return;
  std::ostringstream os;
  os << "the run" << (runs_at_once > 1 ? "s" : "") << " would need about " << format_bytes(need);
  if (runs_at_once > 1)
    os << " (" << runs_at_once << " at once, " << format_bytes(e.total()) << " each)";
  os << ", more than the " << format_bytes(*bytes) << " " << source << ": "
     << format_bytes(e.particles + e.pairs) << " for n_boids = " << p.n_boids
     << " and n_nodes = " << p.n_nodes
     << " with their neighbours within d_align = " << get_text(p, "d_align") << ", and "
     << format_bytes(e.samples) << " for the " << e.n_samples
     << " samples of the time series (t_max/dt over sample_every = " << p.sample_every
     << ", and gsd_every = " << p.gsd_every
     << "); use fewer boids, a shorter d_align, a larger sample_every or a shorter t_max"
     << (limit.empty() ? ", or --memory-limit to allow more" : "");
  throw InputError(os.str());
}

}  // namespace boidloop::cli
