#pragma once
// The swim pressure's response to the loop's shape, mode by mode (Eqs. 23, 28): the transfer
// function H_m = <p_m w_m*> / <|w_m|^2> over a window of samples, w_m the displacement modes and
// p_m the pressure modes (complex_modes.hpp), and its in-phase and lagging parts
//   beta_m  = Re H_m / (T k^2),
//   delta_m = -sgn(omega) Im H_m / (T k^2),     k = m / R,
// omega the wave's frequency with c ~ e^{-i omega t} (> 0 counter-clockwise). The sign makes
// delta_m > 0 the part that feeds the wave whichever way it travels: with
// p_m = T k^2 (beta + i h) w_m the flat loop's Eq. (21) gives mu lambda^2 = -(alpha k^4 +
// T (1 - beta) k^2) + i h T k^2, whose root near lambda = -i omega grows at -sgn(omega) h T k^2 /
// (2 mu |omega|): Eq. (30) with delta_lag = delta_m. Eq. (28)'s delta_lag, whose sign follows
// sign(k v0 - omega) for a wave relative to the boids, is delta_m sign(v0 - u) with u the wave's
// phase velocity along the boids' flow.

#include <complex>
#include <span>

namespace boidloop {

/// H = sum p_j conj(w_j) / sum |w_j|^2 over the samples j; 0 when w is zero throughout.
std::complex<double> transfer_function(std::span<const std::complex<double>> p,
                                       std::span<const std::complex<double>> w);

struct PressureResponse {
  std::complex<double> h;  // H_m
  double beta = 0;         // Re H / (T k^2)
  double delta = 0;        // -sgn(omega) Im H / (T k^2)
};

/// H_m and its parts for tension T, wave number k and wave frequency omega.
PressureResponse pressure_response(std::span<const std::complex<double>> p,
                                   std::span<const std::complex<double>> w, double tension,
                                   double k, double omega);

}  // namespace boidloop
