#include "analysis/pressure_response.hpp"

namespace boidloop {

std::complex<double> transfer_function(std::span<const std::complex<double>> p,
                                       std::span<const std::complex<double>> w) {
  std::complex<double> cross = 0;
  double power = 0;
  for (std::size_t j = 0; j < p.size() && j < w.size(); ++j) {
    cross += p[j] * std::conj(w[j]);
    power += std::norm(w[j]);
  }
  return power > 0 ? cross / power : 0.0;
}

PressureResponse pressure_response(std::span<const std::complex<double>> p,
                                   std::span<const std::complex<double>> w, double tension,
                                   double k, double omega) {
  PressureResponse r;
  r.h = transfer_function(p, w);
  const double scale = tension * k * k;
  if (scale == 0) return r;
  r.beta = r.h.real() / scale;
  r.delta = (omega < 0 ? 1.0 : -1.0) * r.h.imag() / scale;
  return r;
}

}  // namespace boidloop
