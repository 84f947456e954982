#pragma once
// Wall time per phase of Simulation::step, accumulated over steps.

#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>

namespace boidloop {

enum class Phase { grid, boid_forces, boundary_forces, interact_forces, integrate, check, count };

inline constexpr std::array<std::string_view, 6> kPhaseNames{
    "grid", "boid_forces", "boundary_forces", "interact_forces", "integrate", "check"};

struct Profile {
  std::array<std::int64_t, static_cast<int>(Phase::count)> ns{};  // nanoseconds per phase
  std::int64_t steps = 0;
  double seconds(Phase p) const { return 1e-9 * static_cast<double>(ns[static_cast<int>(p)]); }
  double total_seconds() const;
};

/// Times one phase: construct before it, call stop() after it.
class PhaseTimer {
 public:
  PhaseTimer(Profile& p, Phase phase)
      : profile_(p), phase_(phase), start_(std::chrono::steady_clock::now()) {}
  void stop() {
    const auto now = std::chrono::steady_clock::now();
    profile_.ns[static_cast<int>(phase_)] +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(now - start_).count();
  }

 private:
  Profile& profile_;
  Phase phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace boidloop
