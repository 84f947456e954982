#include "core/containment.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace boidloop {

namespace {

// Does edge (j -> i) cross the horizontal ray from (x, y) towards +x? Without a branch: which
// edges a boid's ray crosses is unpredictable, and a mispredicted branch costs more than the
// division (whose result is discarded, inf or NaN included, when the edge does not straddle y).
inline bool crosses(double x, double y, double xi, double yi, double xj, double yj) {
  const bool straddles = (yi > y) != (yj > y);
  return straddles & (x < xj + (y - yj) * (xi - xj) / (yi - yj));
}

}  // namespace

bool inside_polygon(double x, double y, const double* px, const double* py, int n) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) inside ^= crosses(x, y, px[i], py[i], px[j], py[j]);
  return inside;
}

int count_escaped(const State& s) {
  const int n = s.n_nodes(), nb = s.n_boids();
  if (n < 3) return nb;
  // Edges binned into horizontal strips by the y-range they span: a boid's ray can only cross
  // the edges of its own strip, a few for a loop, instead of all N_nodes.
  const auto [ylo_it, yhi_it] = std::minmax_element(s.ny.begin(), s.ny.end());
  const double ylo = *ylo_it, yhi = *yhi_it;
  const int strips = n;  // about two edges per strip for a loop
  const double scale = yhi > ylo ? strips / (yhi - ylo) : 0.0;
  auto strip_of = [&](double y) {
    return std::clamp(static_cast<int>((y - ylo) * scale), 0, strips - 1);
  };
  // Edge i joins node i-1 to node i; first[k] .. first[k+1] index the edges of strip k, copied
  // in strip order so that a boid's test reads one contiguous run.
  struct Edge {
    double xi, yi, xj, yj;
  };
  std::vector<int> first(static_cast<std::size_t>(strips) + 1, 0);
  std::vector<std::pair<int, int>> span(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int j = i == 0 ? n - 1 : i - 1;
    span[i] = {strip_of(std::min(s.ny[i], s.ny[j])), strip_of(std::max(s.ny[i], s.ny[j]))};
    for (int k = span[i].first; k <= span[i].second; ++k) ++first[k + 1];
  }
  for (int k = 0; k < strips; ++k) first[k + 1] += first[k];
  std::vector<Edge> edges(static_cast<std::size_t>(first[strips]));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int j = i == 0 ? n - 1 : i - 1;
    for (int k = span[i].first; k <= span[i].second; ++k)
      edges[fill[k]++] = {s.nx[i], s.ny[i], s.nx[j], s.ny[j]};
  }
  int out = 0;
  for (int b = 0; b < nb; ++b) {
    const double x = s.x[b], y = s.y[b];
    bool inside = false;
    if (y >= ylo && y <= yhi) {
      const int k = strip_of(y);
      for (int e = first[k]; e < first[k + 1]; ++e) {
        const Edge& g = edges[e];
        inside ^= crosses(x, y, g.xi, g.yi, g.xj, g.yj);
      }
    }
    out += !inside;
  }
  return out;
}

}  // namespace boidloop
