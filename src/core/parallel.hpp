#pragma once
// Loops inside a step run on threads only when worth it: below a few thousand items the fork and
// join of an OpenMP region cost more than the loop. Each item writes only its own outputs, so the
// results are the same for any thread count.

namespace boidloop {

inline constexpr int kParallelMinItems = 8192;

inline bool go_parallel(int threads, int items) {
  return threads > 1 && items >= kParallelMinItems;
}

/// body(i) for i in [0, n), n pieces of work that hold `items` items in all: on `threads` threads
/// from kParallelMinItems items, else a plain loop (no OpenMP call at all, and the compiler may
/// vectorise it).
template <class Body>
void parallel_pieces(int threads, int n, int items, Body&& body) {
  if (go_parallel(threads, items)) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < n; ++i) body(i);
  } else {
    for (int i = 0; i < n; ++i) body(i);
  }
}

/// body(i) for i in [0, n), each i an item.
template <class Body>
void parallel_for(int threads, int n, Body&& body) {
  parallel_pieces(threads, n, n, body);
}

}  // namespace boidloop
