#pragma once
// A counter-based generator: draw number `counter` of stream `stream` under `seed` is a pure
// function of the three, so a seed means the same start on every platform and for any thread
// count. The mixing function is the SplitMix64 finaliser (Steele, Lea, Flood 2014), applied twice.

#include <cstdint>

namespace boidloop::rng {

/// 64 well-mixed bits for (seed, stream, counter).
std::uint64_t bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

/// A double uniform in [0, 1) with 53 random bits.
double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

/// A standard normal number from draws 2 counter and 2 counter + 1 of the stream (Box-Muller with
/// the portable log, sqrt and cos of core/portable_math.hpp: the same bits on every platform).
double normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

/// The streams of the noise of step n (core/integrator.hpp): rotation kRotationStreams + n, draw
/// pair `id` for the boid of initial index id; reversal kReversalStreams + n, draw id. Apart from
/// each other for n < 2^61 and from the initial conditions' streams 0 .. n_boids - 1.
inline constexpr std::uint64_t kRotationStreams = 1ULL << 62;
inline constexpr std::uint64_t kReversalStreams = 3ULL << 61;

}  // namespace boidloop::rng
