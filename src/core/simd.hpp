#pragma once
// Small fixed-width vectors of doubles (GCC and Clang vector extensions). Each operation acts
// lane by lane with the IEEE 754 operation of the scalar code, so a loop written with them gives
// the same bits as the scalar loop it replaces, on every platform: AVX2 here, WebAssembly SIMD or
// plain scalars elsewhere. They fix nothing about the order of sums; the code that uses them does.

namespace boidloop {

using v2d = double __attribute__((vector_size(16)));
using v4d = double __attribute__((vector_size(32)));

/// {a0, a1, b0, b1}.
inline v4d concat(v2d a, v2d b) {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3);
}

}  // namespace boidloop
