#include "analysis/mode_waves.hpp"

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

namespace boidloop {

namespace {

constexpr double kPi = std::numbers::pi;

// |X(omega)| / sum h for the windowed series hc = h_j c_j; the phases by one recurrence.
double spectrum(std::span<const double> t, const std::vector<std::complex<double>>& hc,
                double h_sum, double omega) {
  const std::complex<double> rot = std::polar(1.0, omega * (t[1] - t[0]));
  std::complex<double> phase = std::polar(1.0, omega * t[0]), sum = 0;
  for (const std::complex<double>& v : hc) {
    sum += v * phase;
    phase *= rot;
  }
  return std::abs(sum) / h_sum;
}

// The largest |X| on [lo, hi]: a grid, then golden section about its best point.
std::pair<double, double> peak(std::span<const double> t,
                               const std::vector<std::complex<double>>& hc, double h_sum, double lo,
                               double hi, double spacing) {
  const int n = static_cast<int>(std::ceil((hi - lo) / spacing));
  double best = lo, best_amp = -1;
  for (int k = 0; k <= n; ++k) {
    const double w = lo + (hi - lo) * k / n;
    const double a = spectrum(t, hc, h_sum, w);
    if (a > best_amp) best = w, best_amp = a;
  }
  double a = std::max(lo, best - spacing), b = std::min(hi, best + spacing);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = spectrum(t, hc, h_sum, x1), f2 = spectrum(t, hc, h_sum, x2);
  for (int it = 0; it < 100 && b - a > 1e-13 * (1 + std::fabs(best)); ++it) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = spectrum(t, hc, h_sum, x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = spectrum(t, hc, h_sum, x2);
    }
  }
  const double w = 0.5 * (a + b);
  return {w, spectrum(t, hc, h_sum, w)};
}

}  // namespace

ModeWave wave_frequencies(std::span<const double> t, std::span<const std::complex<double>> c) {
  ModeWave wave;
  const int n = static_cast<int>(t.size());
  if (n < 8 || c.size() != t.size()) return wave;
  std::vector<std::complex<double>> hc(c.size());
  double h_sum = 0;
  for (int j = 0; j < n; ++j) {
    const double h = 0.5 * (1 - std::cos(2 * kPi * (j + 0.5) / n));  // Hann, never exactly 0
    hc[j] = h * c[j];
    h_sum += h;
  }
  const double dt = t[1] - t[0], nyquist = kPi / dt;
  const double spacing = 2 * kPi / (dt * n) / 8;
  std::tie(wave.omega_ccw, wave.amp_ccw) = peak(t, hc, h_sum, 0, nyquist, spacing);
  std::tie(wave.omega_cw, wave.amp_cw) = peak(t, hc, h_sum, -nyquist, 0, spacing);
  return wave;
}

std::vector<double> mode_envelope(std::span<const double> t,
                                  std::span<const std::complex<double>> c, double omega) {
  const std::size_t n = t.size();
  std::vector<double> e(n, 0.0);
  if (n < 2 || c.size() != n) return e;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t a = j == 0 ? 0 : j - 1, b = j + 1 == n ? j : j + 1;
    const std::complex<double> dc = (c[b] - c[a]) / (t[b] - t[a]);
    e[j] = std::norm(c[j]) + (omega != 0 ? std::norm(dc) / (omega * omega) : 0.0);
  }
  return e;
}

GrowthFit mode_growth(std::span<const double> t, std::span<const std::complex<double>> c,
                      double omega, const GrowthFitOptions& opt) {
  std::vector<double> y = mode_envelope(t, c, omega);
  for (double& v : y) v = v > 0 ? 0.5 * std::log(v) : -350.0;  // ln(E)/2; 0 as far below as 1e-152
  return fit_growth(t, y, opt);
}

}  // namespace boidloop
