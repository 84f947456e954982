#include "core/profile.hpp"

namespace boidloop {

double Profile::total_seconds() const {
  std::int64_t t = 0;
  for (auto v : ns) t += v;
  return 1e-9 * static_cast<double>(t);
}

}  // namespace boidloop
