#include "analysis/mode_series.hpp"

namespace boidloop {

void ModeSeries::record(const State& s, double dt) {
  samples_.push_back(
      {s.step, static_cast<double>(s.step) * dt, loop_rotation(s), displacement_modes(s, m_max_)});
}

std::vector<double> ModeSeries::times() const {
  std::vector<double> t;
  t.reserve(samples_.size());
  for (const ModeSample& s : samples_) t.push_back(s.t);
  return t;
}

std::vector<std::complex<double>> ModeSeries::series(int m) const {
  std::vector<std::complex<double>> c;
  c.reserve(samples_.size());
  for (const ModeSample& s : samples_)
    c.push_back(m >= 0 && static_cast<std::size_t>(m) < s.c.size() ? s.c[m] : 0.0);
  return c;
}

double ModeSeries::mean_rotation(double t0, double t1) const {
  double sum = 0;
  int n = 0;
  for (const ModeSample& s : samples_)
    if (s.t >= t0 && s.t <= t1) sum += s.rotation, ++n;
  return n > 0 ? sum / n : 0.0;
}

}  // namespace boidloop
