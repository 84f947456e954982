#include "core/containment.hpp"

namespace boidloop {

bool inside_polygon(double x, double y, const double* px, const double* py, int n) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const bool straddles = (py[i] > y) != (py[j] > y);
    if (straddles && x < px[j] + (y - py[j]) * (px[i] - px[j]) / (py[i] - py[j])) inside = !inside;
  }
  return inside;
}

int count_escaped(const State& s) {
  int out = 0;
  for (int i = 0; i < s.n_boids(); ++i)
    if (!inside_polygon(s.x[i], s.y[i], s.nx.data(), s.ny.data(), s.n_nodes())) ++out;
  return out;
}

}  // namespace boidloop
