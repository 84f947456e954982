#include "analysis/loop_tension.hpp"
#include "analysis/norm.hpp"

namespace boidloop {

double spring_tension(const Model& m, const State& s) {
  const int n = s.n_nodes();
  if (n == 0) return 0;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    sum += m.k_s * (norm(s.nx[j] - s.nx[i], s.ny[j] - s.ny[i]) - m.delta_s);  // Eq. (18)
  }
  return sum / n;
}

}  // namespace boidloop
