#include "core/rng.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

#include "core/portable_math.hpp"

namespace boidloop::rng {

std::uint64_t stream_key(std::uint64_t seed, std::uint64_t stream) {
  return detail::mix(seed + 0x9e3779b97f4a7c15ULL * (stream + 1));
}

std::uint64_t bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return keyed_bits(stream_key(seed, stream), counter);
}

double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return uniform_of(bits(seed, stream, counter));
}

namespace {

// The Box-Muller pair of draws b1, b2 (a scalar or four lanes): z0 = r cos(theta), z1 =
// r sin(theta). u2 = m 2^-53 is reduced exactly: q = m / 2^51 rounded is the nearest quarter
// turn, and the rest m - q 2^51, an integer of at most 50 bits, turns into theta - q pi/2 in
// [-pi/4, pi/4] with one rounding, so the kernels need no general reduction.
template <class F, class U>
[[gnu::always_inline]] inline void box_muller(U b1, U b2, F& z0, F& z1) {
  using pmath::detail::bits64, pmath::detail::real64;
  const F u1 = 1.0 - (real64((b1 >> 12) | 0x3ff0000000000000ULL) - 1.0);  // exact, in (0, 1]
  const F r = pmath::detail::sqrt_lanes(-2.0 * pmath::log_normal(u1));
  const U m = b2 >> 11;
  const U q = (m + (1ULL << 50)) >> 51;
  constexpr double kTurnPerUnit = 2 * std::numbers::pi * 0x1.0p-53;
  const F rest = pmath::detail::int_to_real(m - (q << 51)) * kTurnPerUnit;
  F s, c;
  pmath::detail::by_quadrant(pmath::detail::sin_kernel(rest), pmath::detail::cos_kernel(rest), q, s,
                             c);
  z0 = r * c;
  z1 = r * s;
}

// Normal numbers 2 pair .. 2 pair + 7 of the stream of `key`, in order.
[[gnu::always_inline]] inline void eight_normals(std::uint64_t key, std::uint64_t pair, double* z) {
  const v4u pairs = v4u{0, 1, 2, 3} + pair;
  v4d z0, z1;
  box_muller(keyed_bits(key, 2 * pairs), keyed_bits(key, 2 * pairs + 1), z0, z1);
  const v4d lo = __builtin_shufflevector(z0, z1, 0, 4, 1, 5);
  const v4d hi = __builtin_shufflevector(z0, z1, 2, 6, 3, 7);
  std::memcpy(z, &lo, sizeof lo);
  std::memcpy(z + 4, &hi, sizeof hi);
}

}  // namespace

void normals(std::uint64_t seed, std::uint64_t stream, std::uint64_t first, int n, double* z) {
  const std::uint64_t key = stream_key(seed, stream);
  int j = 0;
  // Sixteen at a time: the two groups' long chains (hash, division, square root) overlap.
  for (; j + 16 <= n; j += 16) {
    eight_normals(key, (first + j) / 2, z + j);
    eight_normals(key, (first + j) / 2 + 4, z + j + 8);
  }
  for (; j + 8 <= n; j += 8) eight_normals(key, (first + j) / 2, z + j);
  if (j < n) {
    double tail[8];
    eight_normals(key, (first + j) / 2, tail);
    std::memcpy(z + j, tail, sizeof(double) * static_cast<std::size_t>(n - j));
  }
}

double normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t key = stream_key(seed, stream), pair = index / 2;
  double z0, z1;
  box_muller(keyed_bits(key, 2 * pair), keyed_bits(key, 2 * pair + 1), z0, z1);
  return index % 2 == 0 ? z0 : z1;
}

}  // namespace boidloop::rng
