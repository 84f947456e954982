#pragma once
// The samples of a run: observables and boundary modes every sample_every steps (or every
// trajectory frame when recomputed by `boidloop analyze`).

#include <span>
#include <vector>

#include "analysis/classify.hpp"

namespace boidloop {

class TimeSeries {
 public:
  explicit TimeSeries(ObserveOptions opt = {}, int m_max = 40) : opt_(opt), m_max_(m_max) {}

  /// Records the observables and modes of `s` at t = s.step * dt.
  void record(const State& s, double dt) {
    samples_.push_back(make_sample(s, static_cast<double>(s.step) * dt, m_max_, opt_));
  }
  /// Appends a sample recorded before (a restarted run's history, from its checkpoint).
  void append(const ClassifySample& sample) { samples_.push_back(sample); }
  std::span<const ClassifySample> samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }

 private:
  ObserveOptions opt_;
  int m_max_;
  std::vector<ClassifySample> samples_;
};

}  // namespace boidloop
