#pragma once
// The runs of a sweep: every combination of the varied values, each replicated with its own
// derived seed, in one deterministic order.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "sweep/spec.hpp"

namespace boidloop::sweep {

/// One run of a sweep.
struct RunPoint {
  int index = 0;         // the point: which combination of varied values
  int replica = 0;       // 0 .. runs_per_point-1; with starts, from starts[replica / replicas]
  std::string dir_name;  // e.g. "p0003-r0", relative to the sweep's output directory
  Params params;         // base, varied and derived keys and the derived seed applied
  std::vector<std::pair<std::string, double>> varied;   // as in [vary], file order
  std::vector<std::pair<std::string, double>> derived;  // as in [derived], file order
};

/// The seed of replica `replica` of point `point`: 53 bits of rng::bits(base, stream "sweep",
/// point * 2^32 + replica). It depends on nothing else, not on order, jobs or ranks.
std::uint64_t derived_seed(std::uint64_t base, int point, int replica);

/// Every run, point-major (all replicas of point 0, then point 1, ...; with [sweep] starts, the
/// replicas of the first start, then those of the second). With combine = "product"
/// the first [vary] key varies slowest; with "zip" the i-th values go together. Each run's Params
/// pass validate() and the hard constraints; otherwise throws io::ConfigError naming the point,
/// the key's line and value.
std::vector<RunPoint> expand(const SweepSpec& spec);

/// The runs of points first, first + 1, ... with the given values of the [vary] keys (file order):
/// the points that refinement adds after the grid (sweep/refine.hpp).
std::vector<RunPoint> expand_more(const SweepSpec& spec, int first,
                                  const std::vector<std::vector<double>>& values);

/// The number of points (combinations), not counting replicas.
int point_count(const SweepSpec& spec);

/// The runs of each point: replicas times the number of starts (1 without [sweep] starts).
int runs_per_point(const SweepSpec& spec);

}  // namespace boidloop::sweep
