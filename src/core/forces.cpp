#include "core/forces.hpp"

namespace boidloop {

void Forces::reset(int n_boids, int n_nodes) {
  bx.assign(static_cast<std::size_t>(n_boids), 0.0);
  by.assign(static_cast<std::size_t>(n_boids), 0.0);
  nx.assign(static_cast<std::size_t>(n_nodes), 0.0);
  ny.assign(static_cast<std::size_t>(n_nodes), 0.0);
}

}  // namespace boidloop
