#include "core/containment.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace boidloop {

namespace {

// Does edge (j -> i) cross the horizontal ray from (x, y) towards +x?
inline bool crosses(double x, double y, double xi, double yi, double xj, double yj) {
  return ((yi > y) != (yj > y)) && x < xj + (y - yj) * (xi - xj) / (yi - yj);
}

}  // namespace

bool inside_polygon(double x, double y, const double* px, const double* py, int n) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++)
    if (crosses(x, y, px[i], py[i], px[j], py[j])) inside = !inside;
  return inside;
}

int count_escaped(const State& s) {
  const int n = s.n_nodes(), nb = s.n_boids();
  if (n < 3) return nb;
  // Edges binned into horizontal strips by the y-range they span: a boid's ray can only cross
  // the edges of its own strip, a few for a loop, instead of all N_nodes.
  const auto [ylo_it, yhi_it] = std::minmax_element(s.ny.begin(), s.ny.end());
  const double ylo = *ylo_it, yhi = *yhi_it;
  const int strips = std::max(1, std::min(n, 4 * static_cast<int>(std::sqrt(n))));
  const double scale = yhi > ylo ? strips / (yhi - ylo) : 0.0;
  auto strip_of = [&](double y) {
    return std::clamp(static_cast<int>((y - ylo) * scale), 0, strips - 1);
  };
  // Edge i joins node i-1 to node i; first[k] .. first[k+1] index the edges of strip k.
  std::vector<int> first(static_cast<std::size_t>(strips) + 1, 0), edges;
  auto span_of = [&](int i) {
    const int j = i == 0 ? n - 1 : i - 1;
    return std::pair{strip_of(std::min(s.ny[i], s.ny[j])), strip_of(std::max(s.ny[i], s.ny[j]))};
  };
  for (int i = 0; i < n; ++i)
    for (auto [a, b] = span_of(i); a <= b; ++a) ++first[a + 1];
  for (int k = 0; k < strips; ++k) first[k + 1] += first[k];
  edges.resize(static_cast<std::size_t>(first[strips]));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int i = 0; i < n; ++i)
    for (auto [a, b] = span_of(i); a <= b; ++a) edges[fill[a]++] = i;
  int out = 0;
  for (int b = 0; b < nb; ++b) {
    const double x = s.x[b], y = s.y[b];
    bool inside = false;
    if (y >= ylo && y <= yhi) {
      const int k = strip_of(y);
      for (int e = first[k]; e < first[k + 1]; ++e) {
        const int i = edges[e], j = i == 0 ? n - 1 : i - 1;
        if (crosses(x, y, s.nx[i], s.ny[i], s.nx[j], s.ny[j])) inside = !inside;
      }
    }
    if (!inside) ++out;
  }
  return out;
}

}  // namespace boidloop
