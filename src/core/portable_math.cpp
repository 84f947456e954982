#include "core/portable_math.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace boidloop::pmath {

namespace {

// p * 2^k for k in [-1100, 1100], in two exact steps where 2^k alone is not a normal number.
double scale(double p, int k) {
  if (k > 1023) return p * detail::pow2(1023) * detail::pow2(k - 1023);
  if (k < -1022) return p * detail::pow2(k + 1000) * detail::pow2(-1000);
  return p * detail::pow2(k);
}

}  // namespace

double exp(double x) {
  if (x != x) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.1332191019412) return 0.0;
  if (x <= 0 && x >= -700) return exp_negative(x);
  // Elsewhere: round to nearest with floor (x + 0.5 cannot tie differently here: both roundings
  // give |r| <= ln2/2 + tiny, inside the kernel's accuracy), and a scale reaching subnormals.
  const double k = std::floor(x * detail::inv_ln2 + 0.5);
  const double r = (x - k * detail::ln2_hi) - k * detail::ln2_lo;
  return scale(detail::exp_kernel(r), static_cast<int>(k));
}

namespace {

// Taylor kernels on |r| <= pi/4: truncation below 1e-17.
double sin_kernel(double r) {
  const double r2 = r * r;
  double p = -1.0 / 1307674368000.0;
  p = p * r2 + 1.0 / 6227020800.0;
  p = p * r2 - 1.0 / 39916800.0;
  p = p * r2 + 1.0 / 362880.0;
  p = p * r2 - 1.0 / 5040.0;
  p = p * r2 + 1.0 / 120.0;
  p = p * r2 - 1.0 / 6.0;
  return r + r * (r2 * p);
}

double cos_kernel(double r) {
  const double r2 = r * r;
  double p = 1.0 / 20922789888000.0;
  p = p * r2 - 1.0 / 87178291200.0;
  p = p * r2 + 1.0 / 479001600.0;
  p = p * r2 - 1.0 / 3628800.0;
  p = p * r2 + 1.0 / 40320.0;
  p = p * r2 - 1.0 / 720.0;
  p = p * r2 + 1.0 / 24.0;
  return 1.0 - 0.5 * r2 + r2 * r2 * p;
}

}  // namespace

void sincos(double x, double& s, double& c) {
  // x = q pi/2 + r. pi/2 in three parts of 33 bits each (fdlibm), so q * part is exact for
  // |q| < 2^20.
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;
  constexpr double pio2_2 = 6.07710050630396597660e-11;
  constexpr double pio2_3 = 2.02226624871116645580e-21;
  const double q = std::floor(x * two_over_pi + 0.5);
  const double r = ((x - q * pio2_1) - q * pio2_2) - q * pio2_3;
  const double sr = sin_kernel(r);
  const double cr = cos_kernel(r);
  switch (static_cast<long long>(q) & 3) {
    case 0:
      s = sr;
      c = cr;
      break;
    case 1:
      s = cr;
      c = -sr;
      break;
    case 2:
      s = -sr;
      c = -cr;
      break;
    default:
      s = -cr;
      c = sr;
      break;
  }
}

double log(double x) {
  if (x != x || x < 0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0) return -std::numeric_limits<double>::infinity();
  if (x > std::numeric_limits<double>::max()) return x;
  int k = 0;
  if (x < std::numeric_limits<double>::min()) x *= detail::pow2(54), k = -54;  // exact
  const auto b = detail::bit_cast<std::uint64_t>(x);
  k += static_cast<int>((b >> 52) & 0x7ff) - 1023;
  // The mantissa as a number in [1, 2), then in [sqrt(1/2), sqrt(2)) (halving is exact).
  double m = detail::bit_cast<double>((b & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  if (m > 1.4142135623730951) m *= 0.5, ++k;
  // f = m - 1 is exact (Sterbenz). With s = f/(2 + f): 2s = f - s f, so
  // ln(1 + f) = 2s + 2s^3/3 + ... = f - s (f - T) with T = 2s^2/3 + 2s^4/5 + ...: the leading
  // f carries no rounding, and s only enters the correction.
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  double p = 2.0 / 23;
  p = p * z + 2.0 / 21;
  p = p * z + 2.0 / 19;
  p = p * z + 2.0 / 17;
  p = p * z + 2.0 / 15;
  p = p * z + 2.0 / 13;
  p = p * z + 2.0 / 11;
  p = p * z + 2.0 / 9;
  p = p * z + 2.0 / 7;
  p = p * z + 2.0 / 5;
  p = p * z + 2.0 / 3;
  const double t = z * p;
  const double ln_m = f - s * (f - t);
  const double dk = k;  // k ln2_hi is exact for |k| < 2^11
  return dk * detail::ln2_hi + (dk * detail::ln2_lo + ln_m);
}

}  // namespace boidloop::pmath
