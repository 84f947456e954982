#pragma once
// Loops inside a step run on threads only when worth it: below a few thousand items the fork and
// join of an OpenMP region cost more than the loop. Each item writes only its own outputs, so the
// results are the same for any thread count.

namespace boidloop {

inline constexpr int kParallelMinItems = 8192;

inline bool go_parallel(int threads, int items) {
  return threads > 1 && items >= kParallelMinItems;
}

/// body(i) for i in [0, n): on `threads` threads above kParallelMinItems, else a plain loop (no
/// OpenMP call at all, and the compiler may vectorise it).
template <class Body>
void parallel_for(int threads, int n, Body&& body) {
  if (go_parallel(threads, n)) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i) body(i);
  } else {
    for (int i = 0; i < n; ++i) body(i);
  }
}

}  // namespace boidloop
