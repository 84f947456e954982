#pragma once
// The waves of one boundary mode from its complex series c_m(t) (complex_modes.hpp): the angular
// frequencies of its counter-clockwise and clockwise parts, and its growth rate.
//
// Frequencies. With c ~ e^{-i omega t}, omega > 0 is a counter-clockwise wave and omega < 0 a
// clockwise one (complex_modes.hpp), so the two directions are the two halves of the spectrum of
// c. The spectrum is X(omega) = sum_j h_j c_j e^{i omega t_j} with a Hann window h; each half's
// peak is found on a grid eight times finer than the spacing 2 pi / duration and then refined by
// golden section. For one tone, growing or not, |X| is largest exactly at its frequency (h e^{gamma
// t} is positive, so no shift of omega can add the terms better than none); the other part's
// leakage through the Hann window's side lobes shifts it little when the two are several spacings
// apart.
//
// Growth. A standing wave has |c| passing near zero twice a period, so ln |c| is no exponential;
// the mode's envelope E = |c|^2 + |dc/dt|^2 / omega^2 (omega the stronger part's frequency, dc/dt
// by central differences) is A^2 e^{2 gamma t} for a standing wave up to terms of order
// gamma / omega, and (2 + gamma^2/omega^2) |c|^2 for a travelling one. gamma is the slope of
// ln(E)/2 in its exponential window, chosen by fit_growth (growth_fit.hpp).

#include <complex>
#include <span>
#include <vector>

#include "analysis/growth_fit.hpp"

namespace boidloop {

struct ModeWave {
  double omega_ccw = 0;  // > 0: the frequency of the counter-clockwise part (t_R^-1)
  double amp_ccw = 0;    // its amplitude (|X| / sum h: A for a steady tone A e^{-i omega t})
  double omega_cw = 0;   // < 0: the frequency of the clockwise part
  double amp_cw = 0;
  /// The frequency of the stronger part.
  double dominant() const { return amp_ccw >= amp_cw ? omega_ccw : omega_cw; }
};

/// The two parts of c(t) sampled at the equally spaced times t (at least 8 samples; fewer give
/// zeros).
ModeWave wave_frequencies(std::span<const double> t, std::span<const std::complex<double>> c);

/// The envelope E of c(t) at frequency omega (above), one value per sample.
std::vector<double> mode_envelope(std::span<const double> t,
                                  std::span<const std::complex<double>> c, double omega);

/// The growth rate of c(t): the slope of ln(E)/2 in its exponential window (fit_growth).
GrowthFit mode_growth(std::span<const double> t, std::span<const std::complex<double>> c,
                      double omega, const GrowthFitOptions& opt = {});

}  // namespace boidloop
