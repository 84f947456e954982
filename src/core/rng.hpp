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

}  // namespace boidloop::rng
