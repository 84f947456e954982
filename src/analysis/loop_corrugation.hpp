#pragma once
// The loop's corrugation along its length: where along the loop the short waves are. At node i,
// the radius about the node centroid minus its running mean over the 2 h + 1 nodes centred on i,
// which removes the loop's large-scale shape (wavelengths beyond about (2 h + 1) Delta_s); then
// the root mean square of that over each of `bins` equal arcs of node index (node i is in arc
// floor(bins i / N_nodes), the arc fraction s of docs/model.md's profiles).

#include <vector>

#include "core/state.hpp"

namespace boidloop {

/// The rms corrugation of each arc; `bins` in [1, N_nodes], `half_window` h in [1, N_nodes / 2).
std::vector<double> corrugation_by_arc(const State& s, int bins, int half_window);

}  // namespace boidloop
