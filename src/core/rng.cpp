#include "core/rng.hpp"

#include <cmath>
#include <numbers>

#include "core/portable_math.hpp"

namespace boidloop::rng {

namespace {
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::uint64_t bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const std::uint64_t key = mix(seed + 0x9e3779b97f4a7c15ULL * (stream + 1));
  return mix(key ^ mix(counter + 0xd1b54a32d192ed03ULL));
}

double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return static_cast<double>(bits(seed, stream, counter) >> 11) * 0x1.0p-53;
}

double normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const double u1 = 1.0 - uniform(seed, stream, 2 * counter);  // in (0, 1]: a finite log
  const double u2 = uniform(seed, stream, 2 * counter + 1);
  double s, c;
  pmath::sincos(2.0 * std::numbers::pi * u2, s, c);
  return std::sqrt(-2.0 * pmath::log(u1)) * c;
}

}  // namespace boidloop::rng
