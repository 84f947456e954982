#pragma once
// Wall time per phase of Simulation::step, accumulated over steps.

#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>

namespace boidloop {

enum class Phase {
  grid,
  boid_forces,
  boundary_forces,
  interact_forces,
  self_repel_forces,
  integrate,
  check,
  count
};

inline constexpr std::array<std::string_view, 7> kPhaseNames{
    "grid",      "boid_forces", "boundary_forces", "interact_forces", "self_repel_forces",
    "integrate", "check"};

struct Profile {
  std::array<std::int64_t, static_cast<int>(Phase::count)> ns{};  // nanoseconds per phase
  std::int64_t steps = 0;
  double seconds(Phase p) const { return 1e-9 * static_cast<double>(ns[static_cast<int>(p)]); }
  double total_seconds() const;
};

/// Times consecutive phases with one clock reading between each two: construct at the start of
/// the first, call lap(phase) at the end of each.
class PhaseClock {
 public:
  explicit PhaseClock(Profile& p) : profile_(p), last_(std::chrono::steady_clock::now()) {}
  void lap(Phase phase) {
    const auto now = std::chrono::steady_clock::now();
    profile_.ns[static_cast<int>(phase)] +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(now - last_).count();
    last_ = now;
  }

 private:
  Profile& profile_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace boidloop
