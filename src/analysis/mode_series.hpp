#pragma once
// The complex boundary modes of a run over time: at every sample, c_m for m = 1..m_max
// (complex_modes.hpp, the angle average) and the loop's mean rotation, against which waves are
// measured. Per mode, series(m) is what mode_waves.hpp and pressure_response.hpp read.

#include <complex>
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/complex_modes.hpp"

namespace boidloop {

struct ModeSample {
  std::int64_t step = 0;
  double t = 0;
  double rotation = 0;  // loop_rotation(): the nodes' mean angular velocity
  ModeVector c;         // c_0..c_m_max
};

class ModeSeries {
 public:
  explicit ModeSeries(int m_max = 40) : m_max_(m_max) {}

  /// Records the modes of `s` at t = s.step * dt.
  void record(const State& s, double dt);
  void append(ModeSample sample) { samples_.push_back(std::move(sample)); }
  std::span<const ModeSample> samples() const { return samples_; }
  int m_max() const { return m_max_; }

  /// The sample times, and c_m over them (0 where m is beyond a sample's modes).
  std::vector<double> times() const;
  std::vector<std::complex<double>> series(int m) const;
  /// The mean loop rotation over the samples with t in [t0, t1].
  double mean_rotation(double t0, double t1) const;

 private:
  int m_max_;
  std::vector<ModeSample> samples_;
};

}  // namespace boidloop
