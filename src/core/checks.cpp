#include "core/checks.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace boidloop {

namespace {
// The sum of v in four interleaved partial sums: four independent chains of additions instead of
// one (any order would do: only finiteness is asked).
double sum(const std::vector<double>& v) {
  double t[4] = {0, 0, 0, 0};
  const std::size_t n = v.size(), n4 = n - n % 4;
  for (std::size_t i = 0; i < n4; i += 4)
    t[0] += v[i], t[1] += v[i + 1], t[2] += v[i + 2], t[3] += v[i + 3];
  for (std::size_t i = n4; i < n; ++i) t[0] += v[i];
  return (t[0] + t[1]) + (t[2] + t[3]);
}
}  // namespace

std::optional<std::string> check_finite(const State& s, double dt) {
  // One sum per array is enough to detect: inf or nan anywhere makes it non-finite. Only then
  // search for the culprit. (A finite overflow of the sum itself is also reported, harmlessly.)
  const std::array<const std::vector<double>*, 8> arrays{&s.x,  &s.y,  &s.vx, &s.vy,
                                                         &s.nx, &s.ny, &s.ux, &s.uy};
  static constexpr std::array<const char*, 8> names{"x", "y", "vx", "vy", "x", "y", "ux", "uy"};
  for (std::size_t a = 0; a < arrays.size(); ++a) {
    if (std::isfinite(sum(*arrays[a]))) continue;
    const auto& v = *arrays[a];
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isfinite(v[i])) continue;
      std::ostringstream os;
      os << (a < 4 ? "boid " : "node ") << i << ": " << names[a] << " = " << v[i] << " at step "
         << s.step << " (t = " << static_cast<double>(s.step) * dt << ")";
      return os.str();
    }
  }
  return std::nullopt;
}

}  // namespace boidloop
