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

void sincos(double x, double& s, double& c) {
  // x = q pi/2 + r. pi/2 in three parts of 33 bits each (fdlibm), so q * part is exact for
  // |q| < 2^20.
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;
  constexpr double pio2_2 = 6.07710050630396597660e-11;
  constexpr double pio2_3 = 2.02226624871116645580e-21;
  const double q = std::floor(x * two_over_pi + 0.5);
  const double r = ((x - q * pio2_1) - q * pio2_2) - q * pio2_3;
  const double sr = detail::sin_kernel(r);
  const double cr = detail::cos_kernel(r);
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
  std::uint64_t k_offset = 0;
  if (x < std::numeric_limits<double>::min()) x *= detail::pow2(54), k_offset = 0 - 54ULL;  // exact
  return detail::log_of_bits<double>(detail::bits64(x), k_offset);
}

}  // namespace boidloop::pmath
