#pragma once
// State: everything that evolves, as structures of arrays. It is all a checkpoint holds.

#include <cstdint>
#include <vector>

namespace boidloop {

struct State {
  // Boids: position x, velocity v (Eqs. 1-2). Size n_boids each.
  std::vector<double> x, y, vx, vy;
  // Boundary nodes in loop order: position y, velocity u (Eqs. 8-9); node i is joined to i +- 1
  // cyclically. Size n_nodes each.
  std::vector<double> nx, ny, ux, uy;
  std::int64_t step = 0;  // steps taken; the time is step * dt (never accumulated)

  int n_boids() const { return static_cast<int>(x.size()); }
  int n_nodes() const { return static_cast<int>(nx.size()); }
  void resize(int n_boids, int n_nodes);

  bool operator==(const State&) const = default;
};

/// A 64-bit FNV-1a hash of every bit of the state (step included): the golden-hash contract.
std::uint64_t hash(const State& s);

/// The mean (cx, cy) of the points (x[i], y[i]), summed in index order; NaN for no points.
void centroid(const std::vector<double>& x, const std::vector<double>& y, double& cx, double& cy);

/// The node centroid: centroid(s.nx, s.ny).
inline void node_centroid(const State& s, double& cx, double& cy) {
  centroid(s.nx, s.ny, cx, cy);
}

}  // namespace boidloop
