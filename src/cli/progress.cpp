#include "cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace boidloop::cli {

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s > 1e8) return ">3y";
  const long long whole = std::llround(s);
  if (s < 59.95)
    std::snprintf(buf, sizeof buf, "%.1fs", s + 0.0);  // + 0.0 turns -0 into 0
  else if (whole < 3600)
    std::snprintf(buf, sizeof buf, "%lldm%02llds", whole / 60, whole % 60);
  else
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", whole / 3600, whole % 3600 / 60);
  return buf;
}

ProgressBar::ProgressBar(std::int64_t total, std::string unit, bool enabled, std::FILE* out)
    : total_(total),
      unit_(std::move(unit)),
      enabled_(enabled && isatty(fileno(out))),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string ProgressBar::line(std::int64_t done, std::int64_t total, double elapsed,
                              const std::string& unit, int width) {
  const double frac = total > 0 ? static_cast<double>(done) / total : 1.0;
  const int fill = static_cast<int>(frac * width);
  std::string bar(static_cast<std::size_t>(fill), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double left = rate > 0 ? (total - done) / rate : NAN;
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%s] %3.0f%%  %lld/%lld %s  %s elapsed  %.0f %s/s  %s left",
                bar.c_str(), 100 * frac, static_cast<long long>(done),
                static_cast<long long>(total), unit.c_str(), format_duration(elapsed).c_str(), rate,
                unit.c_str(), format_duration(left).c_str());
  return buf;
}

void ProgressBar::update(std::int64_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(out_, "\r%s\033[K", line(done, total_, elapsed, unit_).c_str());
  std::fflush(out_);
}

void ProgressBar::finish(std::int64_t done) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "\r%s\033[K\n", line(done, total_, elapsed, unit_).c_str());
  std::fflush(out_);
}

}  // namespace boidloop::cli
