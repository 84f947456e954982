#pragma once
// A counter-based generator: draw number `counter` of stream `stream` under `seed` is a pure
// function of the three, so a seed means the same start on every platform and for any thread
// count. The mixing function is the SplitMix64 finaliser (Steele, Lea, Flood 2014), applied twice.

#include <cstdint>

#include "core/simd.hpp"

namespace boidloop::rng {

namespace detail {
// The SplitMix64 finaliser, of a scalar or lane by lane.
template <class U>
U mix(U z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace detail

/// What draws of (seed, stream) have in common, computed once for all their counters.
std::uint64_t stream_key(std::uint64_t seed, std::uint64_t stream);

/// Draw `counter` of the stream whose key is `key` (of a scalar counter, or of four lanes):
/// keyed_bits(stream_key(seed, stream), counter) == bits(seed, stream, counter).
template <class U>
U keyed_bits(std::uint64_t key, U counter) {
  return detail::mix(key ^ detail::mix(counter + 0xd1b54a32d192ed03ULL));
}

/// 64 well-mixed bits for (seed, stream, counter).
std::uint64_t bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

/// A double uniform in [0, 1) with the 53 high bits of a draw.
inline double uniform_of(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}
double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

/// Standard normal numbers first, first + 1, ..., first + n - 1 of a stream, into z[0 .. n)
/// (first even). Numbers 2k and 2k + 1 are the pair of Box-Muller from draws 2k and 2k + 1:
/// r cos(theta) and r sin(theta), with r = sqrt(-2 ln u1), u1 in (0, 1] from the 52 high bits
/// of draw 2k, and theta = 2 pi u2, u2 in [0, 1) from the 53 high bits of draw 2k + 1. The
/// portable ln and sin/cos of core/portable_math.hpp, four pairs at a time without branches:
/// the same bits on every platform, and those of normal().
void normals(std::uint64_t seed, std::uint64_t stream, std::uint64_t first, int n, double* z);

/// Standard normal number `index` of a stream (one lane of normals()).
double normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

/// The streams of the noise of step n (core/integrator.hpp): rotation kRotationStreams + n,
/// normal number id for the boid of initial index id; reversal kReversalStreams + n, draw id.
/// Apart from each other for n < 2^61 and from the initial conditions' streams 0 .. n_boids - 1.
inline constexpr std::uint64_t kRotationStreams = 1ULL << 62;
inline constexpr std::uint64_t kReversalStreams = 3ULL << 61;

}  // namespace boidloop::rng
