#pragma once
// Small fixed-width vectors of doubles and floats (GCC and Clang vector extensions). Each operation
// acts lane by lane with the IEEE 754 operation of the scalar code, so a loop written with them
// gives the same bits as the scalar loop it replaces, on every platform: AVX2 here, WebAssembly
// SIMD or plain scalars elsewhere. They fix nothing about the order of sums; the code that uses
// them does.

#ifdef __AVX__
#include <immintrin.h>
#endif

#include <cmath>

namespace boidloop {

using v2d = double __attribute__((vector_size(16)));
using v4d = double __attribute__((vector_size(32)));
using v4l = long long __attribute__((vector_size(32)));           // what comparing two v4d gives
using v4u = unsigned long long __attribute__((vector_size(32)));  // the bits of a v4d
using v4f = float __attribute__((vector_size(16)));
using v8f = float __attribute__((vector_size(32)));
using v8i = int __attribute__((vector_size(32)));  // what comparing two v8f gives: 0 or -1

/// {a0, a1, b0, b1}.
inline v4d concat(v2d a, v2d b) {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3);
}

/// {a0..a3, b0..b3}.
inline v8f concat(v4f a, v4f b) {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}

/// Lane by lane: v where the mask is set, else +0; the larger of x and lo (x itself where they
/// are equal, as the scalar overload); the square root (IEEE, correctly rounded).
inline v4d keep_where(v4l mask, v4d v) {
  return (v4d)((v4l)v & mask);
}
inline v8f at_least(v8f x, float lo) {
  const v8i below = x < (v8f{} + lo);
  return (v8f)(((v8i)(v8f{} + lo) & below) | ((v8i)x & ~below));
}
inline float at_least(float x, float lo) {
  return x < lo ? lo : x;
}
inline v8f sqrt8(v8f v) {
#ifdef __AVX__
  return (v8f)_mm256_sqrt_ps((__m256)v);
#else
  for (int l = 0; l < 8; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}

inline v4d sqrt4(v4d v) {
#ifdef __AVX__
  return (v4d)_mm256_sqrt_pd((__m256d)v);
#else
  for (int l = 0; l < 4; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}

/// Lanes 0-3 and 4-7 of v in double (exact). With AVX, by the instructions that convert a half:
/// the compiler's own conversion of the upper half merges into a register of the previous loop
/// iteration, which chains every iteration of a loop to the one before.
inline v4d low_to_double(v8f v) {
#ifdef __AVX__
  return (v4d)_mm256_cvtps_pd(_mm256_castps256_ps128((__m256)v));
#else
  return __builtin_convertvector(__builtin_shufflevector(v, v, 0, 1, 2, 3), v4d);
#endif
}
inline v4d high_to_double(v8f v) {
#ifdef __AVX__
  return (v4d)_mm256_cvtps_pd(_mm256_extractf128_ps((__m256)v, 1));
#else
  return __builtin_convertvector(__builtin_shufflevector(v, v, 4, 5, 6, 7), v4d);
#endif
}

}  // namespace boidloop
