#pragma once
// When a loop inside a step is worth threads: below a few thousand items the fork and join of a
// parallel region cost more than the loop.

namespace boidloop {

inline constexpr int kParallelMinItems = 8192;

inline bool go_parallel(int threads, int items) {
  return threads > 1 && items >= kParallelMinItems;
}

}  // namespace boidloop
