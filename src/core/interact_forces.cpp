#include "core/interact_forces.hpp"
#include "core/force_laws.hpp"
#include "core/parallel.hpp"

namespace boidloop {

void add_interact_forces(const Model& m, const NeighbourGrid& g, ForceScratch& s, Forces& f,
                         int threads) {
  const InteractLaw law(m);
  PairList& pairs = s.node_pairs;
  find_node_boid_pairs(g, law.cut2, pairs);
  const int n = pairs.size();
  pairs.k.resize(static_cast<std::size_t>(n));
  const double* __restrict r2 = pairs.r2.data();
  double* __restrict k = pairs.k.data();
  const InteractLaw local = law;  // a copy the stores to k cannot alias, so the loop vectorises
  parallel_for(threads, n, [k, r2, local](int p) { k[p] = local.over_r(std::sqrt(r2[p])); });
  // Pair order fixes the order of every particle's sum, for any thread count. Pairs come
  // grouped by node, whose sum stays in registers.
  const int n_nodes = static_cast<int>(g.nodes.index.size());
  for (int a = 0; a < n_nodes; ++a) {
    double fxa = 0, fya = 0;
    for (int p = pairs.first[a]; p < pairs.first[a + 1]; ++p) {
      const int b = pairs.b[p], boid = g.boids.index[b];
      const double fx = k[p] * (g.nx[a] - g.bx[b]);  // node - boid: pushes both apart
      const double fy = k[p] * (g.ny[a] - g.by[b]);
      fxa += fx, fya += fy;
      f.bx[boid] -= fx, f.by[boid] -= fy;
    }
    const int node = g.nodes.index[a];
    f.nx[node] += fxa, f.ny[node] += fya;
  }
}

void add_interact_forces_all_pairs(const Model& m, const State& s, Forces& f) {
  const InteractLaw law(m);
  for (int j = 0; j < s.n_nodes(); ++j)
    for (int i = 0; i < s.n_boids(); ++i) {
      const double dx = s.nx[j] - s.x[i], dy = s.ny[j] - s.y[i];
      const double r2 = dx * dx + dy * dy;
      if (r2 == 0 || r2 >= law.cut2) continue;
      const double k = law.over_r(std::sqrt(r2));
      f.nx[j] += k * dx, f.ny[j] += k * dy;
      f.bx[i] -= k * dx, f.by[i] -= k * dy;
    }
}

}  // namespace boidloop
