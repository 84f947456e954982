#pragma once
// How much memory a run needs, estimated before it starts from the sizes and the outputs, so that
// a run too large for the machine is refused at once instead of failing after minutes.

#include <cstdint>
#include <string>

#include "core/params.hpp"

namespace boidloop {

struct MemoryEstimate {
  double particles = 0;  // the state, its copies in cell order, the forces and the grids, bytes
  double pairs = 0;      // the pair lists within the cutoffs, for a loop of radius R
  double samples = 0;    // the time series kept for the analysis and written at the end
  std::int64_t n_samples = 0;
  double total() const { return particles + pairs + samples; }
};

/// An upper estimate (within a factor of about two for the uniform and the jammed states) of
/// what `boidloop run` of `p` holds at its largest.
MemoryEstimate estimate_memory(const Params& p);

/// "12.3 GiB", "850 MiB", "4.0 KiB".
std::string format_bytes(double bytes);

}  // namespace boidloop
