#pragma once
// A one-line progress bar on a terminal: fraction done, elapsed, rate, estimated time left.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace boidloop::cli {

class ProgressBar {
 public:
  /// Draws on `out` only when it is a terminal and `enabled`.
  ProgressBar(std::int64_t total, std::string unit, bool enabled, std::FILE* out = stderr);
  /// Redraws at most every 0.2 s.
  void update(std::int64_t done);
  /// Draws the final state and ends the line.
  void finish(std::int64_t done);

  /// The line for `done` of `total` after `elapsed` seconds (no terminal codes), for tests.
  static std::string line(std::int64_t done, std::int64_t total, double elapsed,
                          const std::string& unit, int width = 30);

 private:
  std::int64_t total_;
  std::string unit_;
  bool enabled_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// "1h02m", "3m07s", "12.3s".
std::string format_duration(double seconds);

}  // namespace boidloop::cli
