#include "core/state.hpp"

#include <cstring>

namespace boidloop {

void State::resize(int n_boids, int n_nodes) {
  for (auto* v : {&x, &y, &vx, &vy}) v->assign(static_cast<std::size_t>(n_boids), 0.0);
  for (auto* v : {&nx, &ny, &ux, &uy}) v->assign(static_cast<std::size_t>(n_nodes), 0.0);
}

namespace {
void mix_bytes(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
}
}  // namespace

std::uint64_t hash(const State& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.nx, &s.ny, &s.ux, &s.uy}) {
    const std::uint64_t n = v->size();
    mix_bytes(h, &n, sizeof n);
    mix_bytes(h, v->data(), v->size() * sizeof(double));
  }
  mix_bytes(h, &s.step, sizeof s.step);
  return h;
}

void centroid(const std::vector<double>& x, const std::vector<double>& y, double& cx, double& cy) {
  cx = cy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) cx += x[i], cy += y[i];
  cx /= static_cast<double>(x.size());
  cy /= static_cast<double>(x.size());
}

}  // namespace boidloop
