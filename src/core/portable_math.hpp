#pragma once
// Transcendentals with the same bits on every platform (native, WebAssembly): built from the four
// IEEE 754 operations and floor only, which are exact by the standard, never from the platform's
// libm. core/ is compiled with -ffp-contract=off so that no compiler fuses a multiply and an add.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/simd.hpp"

namespace boidloop::pmath {

namespace detail {
// std::bit_cast where the standard library has it; the same bits through memcpy where it does not
// (the libc++ of Debian's emscripten), which compilers reduce to a register move.
template <class To, class From>
inline To bit_cast(const From& from) {
#if defined(__cpp_lib_bit_cast)
  return std::bit_cast<To>(from);
#else
  static_assert(sizeof(To) == sizeof(From));
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
#endif
}

// ln 2 in two parts (fdlibm): ln2_hi has 32 trailing zero bits, so k * ln2_hi is exact for the
// |k| < 2^11 that occur.
inline constexpr double inv_ln2 = 1.44269504088896338700e+00;
inline constexpr double ln2_hi = 6.93147180369123816490e-01;
inline constexpr double ln2_lo = 1.90821492927058770002e-10;

// e^r for |r| <= ln2/2: Taylor series to r^13 (truncation below 4e-18 relative), Horner, with the
// last step 1 + r p so the leading 1 carries no rounding of r p.
inline double exp_kernel(double r) {
  double p = 1.0 / 6227020800.0;
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  return 1.0 + r * p;
}

// 2^k for -1022 <= k <= 1023, from its exponent bits.
inline double pow2(std::int64_t k) {
  return bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}
}  // namespace detail

namespace detail {
// 2^(j/32), j = 0..31, correctly rounded.
inline constexpr double exp2_32nds[32] = {
    0x1.0000000000000p+0, 0x1.059b0d3158574p+0, 0x1.0b5586cf9890fp+0, 0x1.11301d0125b51p+0,
    0x1.172b83c7d517bp+0, 0x1.1d4873168b9aap+0, 0x1.2387a6e756238p+0, 0x1.29e9df51fdee1p+0,
    0x1.306fe0a31b715p+0, 0x1.371a7373aa9cbp+0, 0x1.3dea64c123422p+0, 0x1.44e086061892dp+0,
    0x1.4bfdad5362a27p+0, 0x1.5342b569d4f82p+0, 0x1.5ab07dd485429p+0, 0x1.6247eb03a5585p+0,
    0x1.6a09e667f3bcdp+0, 0x1.71f75e8ec5f74p+0, 0x1.7a11473eb0187p+0, 0x1.82589994cce13p+0,
    0x1.8ace5422aa0dbp+0, 0x1.93737b0cdc5e5p+0, 0x1.9c49182a3f090p+0, 0x1.a5503b23e255dp+0,
    0x1.ae89f995ad3adp+0, 0x1.b7f76f2fb5e47p+0, 0x1.c199bdd85529cp+0, 0x1.cb720dcef9069p+0,
    0x1.d5818dcfba487p+0, 0x1.dfc97337b9b5fp+0, 0x1.ea4afa2a490dap+0, 0x1.f50765b6e4540p+0};
}  // namespace detail

/// e^x for -700 <= x <= 0 (the range of every force law here) without branches, inline so that
/// force loops vectorise; within 2 ulp. x = (32q + j) ln2/32 + r with |r| <= ln2/64, so
/// e^x = 2^q 2^(j/32) e^r with a degree-6 Taylor series for e^r (truncation below 4e-18).
inline double exp_negative(double x) {
  // Round 32x/ln2 to the nearest integer n by adding and removing 1.5 * 2^52: exact under IEEE
  // round-to-nearest for |32x/ln2| < 2^51, with no call to floor. The sum's low mantissa bits
  // are then n itself, which gives 2^q and j by integer arithmetic alone (no float-to-int
  // conversion, which SSE2 cannot vectorise).
  constexpr double shifter = 6755399441055744.0;
  constexpr double k32_over_ln2 = 46.16624130844683;
  const double t = x * k32_over_ln2 + shifter;
  const double n = t - shifter;
  // ln2_hi/32 and ln2_lo/32 are exact, and n ln2_hi/32 is exact for |n| < 2^21.
  const double r = (x - n * (detail::ln2_hi / 32)) - n * (detail::ln2_lo / 32);
  const auto bits = static_cast<std::int64_t>(detail::bit_cast<std::uint64_t>(t) -
                                              detail::bit_cast<std::uint64_t>(shifter));
  const double two_q =
      detail::bit_cast<double>(static_cast<std::uint64_t>((bits >> 5) + 1023) << 52);
  double p = 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  const double er = 1.0 + r * p;
  return detail::exp2_32nds[bits & 31] * er * two_q;
}

namespace detail {
// The bits of a float (or of each lane: a cast between vectors keeps the bits), and back.
inline int bits_of(float x) {
  return bit_cast<int>(x);
}
inline float float_of(int bits) {
  return bit_cast<float>(bits);
}
inline v8i bits_of(v8f x) {
  return (v8i)x;
}
inline v8f float_of(v8i bits) {
  return (v8f)bits;
}
}  // namespace detail

/// e^x for -80 <= x <= 0 in single precision, within 2 ulp, for F = float or v8f: the vector
/// gives lane by lane the bits of the scalar. x = n ln2 + r with |r| <= ln2/2, so e^x = 2^n e^r
/// with a degree-7 Taylor series for e^r (truncation below 6e-9, a tenth of an ulp), evaluated
/// by Estrin's scheme: three levels of independent products instead of Horner's chain of seven,
/// which a loop of eight lanes waits on.
template <class F>
inline F exp_negative_single(F x) {
  constexpr float shifter = 12582912.0f;  // 1.5 * 2^23: t - shifter is x/ln2 rounded, exactly
  constexpr float inv_ln2 = 1.44269504f;
  constexpr float ln2_hi = 0.693359375f;  // 9 significant bits: n ln2_hi is exact for |n| < 2^15
  constexpr float ln2_lo = -2.12194440e-4f;
  const F t = x * inv_ln2 + shifter;
  const F n = t - shifter;
  const F r = (x - n * ln2_hi) - n * ln2_lo;
  const auto two_n = detail::float_of((detail::bits_of(t) - detail::bits_of(shifter) + 127) << 23);
  const F r2 = r * r, r4 = r2 * r2;
  const F a0 = 1.0f + r, a1 = 0.5f + r * (1.0f / 6);
  const F a2 = 1.0f / 24 + r * (1.0f / 120), a3 = 1.0f / 720 + r * (1.0f / 5040);
  return ((a0 + r2 * a1) + r4 * (a2 + r2 * a3)) * two_n;
}

namespace detail {
// The bits of a double or of each lane of a v4d, and back; all ones where a comparison holds (a
// bool, or a lane of what comparing two v4d gives); a where the mask m is all ones, else b. With
// these, one template body serves a scalar and four lanes with the same operations.
inline std::uint64_t bits64(double x) {
  return bit_cast<std::uint64_t>(x);
}
inline double real64(std::uint64_t b) {
  return bit_cast<double>(b);
}
inline v4u bits64(v4d x) {
  return (v4u)x;
}
inline v4d real64(v4u b) {
  return (v4d)b;
}
inline std::uint64_t ones_where(bool holds) {
  return 0 - static_cast<std::uint64_t>(holds);
}
inline v4u ones_where(v4l holds) {
  return (v4u)holds;
}
template <class U>
U pick(U m, U a, U b) {
  return (a & m) | (b & ~m);
}
inline double sqrt_lanes(double x) {
  return std::sqrt(x);
}
inline v4d sqrt_lanes(v4d x) {
  return sqrt4(x);
}

// The integer k (|k| < 2^51, two's complement in U) as a double, exactly: 1.5 * 2^52 + k has k
// in its low mantissa bits, and the subtraction is exact. No float-to-int instruction, which
// AVX2 lacks for 64 bits.
template <class U>
auto int_to_real(U k) {
  constexpr double shifter = 0x1.8p52;
  return real64(bits64(shifter) + k) - shifter;
}

// Taylor kernels on |r| <= pi/4: truncation below 1e-17.
template <class F>
F sin_kernel(F r) {
  const F r2 = r * r;
  F p = r2 * (-1.0 / 1307674368000.0) + 1.0 / 6227020800.0;
  p = p * r2 - 1.0 / 39916800.0;
  p = p * r2 + 1.0 / 362880.0;
  p = p * r2 - 1.0 / 5040.0;
  p = p * r2 + 1.0 / 120.0;
  p = p * r2 - 1.0 / 6.0;
  return r + r * (r2 * p);
}

template <class F>
F cos_kernel(F r) {
  const F r2 = r * r;
  F p = r2 * (1.0 / 20922789888000.0) - 1.0 / 87178291200.0;
  p = p * r2 + 1.0 / 479001600.0;
  p = p * r2 - 1.0 / 3628800.0;
  p = p * r2 + 1.0 / 40320.0;
  p = p * r2 - 1.0 / 720.0;
  p = p * r2 + 1.0 / 24.0;
  return 1.0 - 0.5 * r2 + r2 * r2 * p;
}

// sin and cos of q pi/2 + r from sr = sin r and cr = cos r, q given by its two low bits, without
// branches: an odd q swaps them, and the sign bits are flipped by exclusive or (a random
// quadrant mispredicts a switch three times in four).
template <class F, class U>
void by_quadrant(F sr, F cr, U q, F& s, F& c) {
  const U swap = U{} - (q & 1);
  const U flip_c = ((q + 1) & 2) << 62, flip_s = (q & 2) << 62;
  c = real64(pick(swap, bits64(sr), bits64(cr)) ^ flip_c);
  s = real64(pick(swap, bits64(cr), bits64(sr)) ^ flip_s);
}

// ln(1 + f) for sqrt(1/2) - 1 <= f < sqrt(2) - 1. With s = f/(2 + f): 2s = f - s f, so
// ln(1 + f) = 2s + 2s^3/3 + ... = f - s (f - T) with T = 2s^2/3 + 2s^4/5 + ...: the leading f
// carries no rounding, and s only enters the correction. The odd series to s^23 (truncation
// below 1e-18 relative), its polynomial in z = s^2 by Estrin's scheme: four levels of
// independent products after the division instead of Horner's chain of ten, which the
// Box-Muller pass would wait on.
template <class F>
F log1p_kernel(F f) {
  const F s = f / (2.0 + f);
  const F z = s * s, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const F a0 = z * (2.0 / 5) + 2.0 / 3, a1 = z * (2.0 / 9) + 2.0 / 7;
  const F a2 = z * (2.0 / 13) + 2.0 / 11, a3 = z * (2.0 / 17) + 2.0 / 15;
  const F a4 = z * (2.0 / 21) + 2.0 / 19;
  const F b0 = a0 + z2 * a1, b1 = a2 + z2 * a3, b2 = a4 + z2 * (2.0 / 23);
  const F t = z * ((b0 + z4 * b1) + z8 * b2);
  return f - s * (f - t);
}

// ln(2^(e + k_offset) m) for a positive normal double of bits b = 2^e m, m in [1, 2): taken to
// sqrt(1/2) <= m < sqrt(2) (halving is exact), f = m - 1 exact (Sterbenz), and k ln2_hi exact
// for |k| < 2^11.
template <class F, class U>
F log_of_bits(U b, U k_offset) {
  F m = real64((b & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  const U big = ones_where(m > (F{} + 1.4142135623730951));
  m = real64(pick(big, bits64(m * 0.5), bits64(m)));
  const F dk = int_to_real(((b >> 52) & 0x7ff) - 1023 + k_offset - big);  // big: -1 or 0
  return dk * ln2_hi + (dk * ln2_lo + log1p_kernel(m - 1.0));
}
}  // namespace detail

/// ln x for a normal positive finite x (double or four lanes), without branches: the bits of
/// pmath::log.
template <class F>
F log_normal(F x) {
  using U = decltype(detail::bits64(x));
  return detail::log_of_bits<F>(detail::bits64(x), U{});
}

/// sin x and cos x for |x| <= 1e6 (double or four lanes), within 2 ulp, without branches: x =
/// q pi/2 + r with q = x 2/pi rounded to nearest by adding and removing 1.5 * 2^52 (whose sum
/// keeps q mod 4 in its low bits), the reduction in three parts as in pmath::sincos. (Its bits
/// may differ from pmath::sincos's where x 2/pi lies within an ulp of a half-integer, which
/// rounds differently from floor(x 2/pi + 0.5).)
template <class F>
void sincos_lanes(F x, F& s, F& c) {
  constexpr double shifter = 0x1.8p52;
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;  // 33 bits each (fdlibm): q * part
  constexpr double pio2_2 = 6.07710050630396597660e-11;  // is exact for |q| < 2^20
  constexpr double pio2_3 = 2.02226624871116645580e-21;
  const F t = x * two_over_pi + shifter;
  const F q = t - shifter;
  const F r = ((x - q * pio2_1) - q * pio2_2) - q * pio2_3;
  detail::by_quadrant(detail::sin_kernel(r), detail::cos_kernel(r), detail::bits64(t), s, c);
}

/// e^x, within 2 ulp of the true value for every finite x (Cody-Waite reduction, degree-13 Taylor).
double exp(double x);

/// ln x for x > 0 (every finite x, subnormals included), within 2 ulp; ln 0 = -inf, and NaN for
/// x < 0. x = 2^k m with sqrt(1/2) <= m < sqrt(2), ln m = 2 atanh(s) with s = (m - 1)/(m + 1),
/// the odd series in s to s^23 (truncation below 1e-18 relative).
double log(double x);

/// sin x and cos x for |x| <= 1e6, within 2 ulp (reduction by pi/2 in three parts, Taylor).
void sincos(double x, double& s, double& c);

}  // namespace boidloop::pmath
