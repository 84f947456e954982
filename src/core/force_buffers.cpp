#include "core/force_buffers.hpp"
#include "core/parallel.hpp"

namespace boidloop {

void Forces::reset(int n_boids, int n_nodes, int threads) {
  bx.resize(static_cast<std::size_t>(n_boids));
  by.resize(static_cast<std::size_t>(n_boids));
  nx.assign(static_cast<std::size_t>(n_nodes), 0.0);
  ny.assign(static_cast<std::size_t>(n_nodes), 0.0);
  parallel_for(threads, n_boids, [this](int i) { bx[i] = 0.0, by[i] = 0.0; });
}

}  // namespace boidloop
