#include "analysis/power_law_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace boidloop {

namespace {

// t_{0.975, dof}, dof = 1..30 (any table of Student's t).
constexpr std::array<double, 30> kT975{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                       2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                       2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                       2.060,  2.056, 2.052, 2.048, 2.045, 2.042};

}  // namespace

double student_t_975(int dof) {
  if (dof < 1) return std::nan("");
  if (dof <= static_cast<int>(kT975.size())) return kT975[dof - 1];
  const double z = 1.959963984540054, v = dof;
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v);
}

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y_lo,
                          std::span<const double> y_hi) {
  PowerLawFit f;
  f.n = static_cast<int>(x.size());
  if (f.n < 3 || y_lo.size() != x.size() || y_hi.size() != x.size()) {
    f.reason = "fewer than 3 points";
    return f;
  }
  std::vector<double> u(x.size()), v(x.size()), s(x.size());
  double smallest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y_lo[i] > 0) || !(y_hi[i] >= y_lo[i])) {
      f.reason = "a value is not > 0, or a bracket is reversed";
      return f;
    }
    u[i] = std::log(x[i]);
    v[i] = 0.5 * (std::log(y_lo[i]) + std::log(y_hi[i]));
    s[i] = (std::log(y_hi[i]) - std::log(y_lo[i])) / std::sqrt(12.0);
    if (s[i] > 0) smallest = smallest > 0 ? std::min(smallest, s[i]) : s[i];
  }
  for (double& si : s)
    if (si == 0) si = smallest > 0 ? smallest : 1e-3;
  double sw = 0, su = 0, sv = 0, suu = 0, suv = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 1 / (s[i] * s[i]);
    sw += w, su += w * u[i], sv += w * v[i], suu += w * u[i] * u[i], suv += w * u[i] * v[i];
  }
  const double det = sw * suu - su * su;
  if (!(det > 1e-12 * sw * suu)) {
    f.reason = "every x is the same";
    return f;
  }
  f.exponent = (sw * suv - su * sv) / det;
  const double intercept = (sv - f.exponent * su) / sw;
  f.prefactor = std::exp(intercept);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = (v[i] - intercept - f.exponent * u[i]) / s[i];
    f.chi2 += r * r;
  }
  const int dof = f.n - 2;
  const double scale = std::max(1.0, f.chi2 / dof);
  f.exponent_err = std::sqrt(sw / det * scale);
  const double t = student_t_975(dof);
  f.exponent_lo = f.exponent - t * f.exponent_err;
  f.exponent_hi = f.exponent + t * f.exponent_err;
  f.ok = true;
  return f;
}

}  // namespace boidloop
