#pragma once
// The observables of a run sampled every sample_every steps.

#include <cstdint>
#include <vector>

#include "analysis/observables.hpp"

namespace boidloop {

struct Sample {
  std::int64_t step = 0;
  double t = 0;
  Observables obs;
};

class TimeSeries {
 public:
  void record(const State& s, double dt) { samples_.push_back({s.step, s.step * dt, observe(s)}); }
  const std::vector<Sample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }

 private:
  std::vector<Sample> samples_;
};

}  // namespace boidloop
