#pragma once
// Which points lie within a distance `band` of the loop (the closed polygon of the nodes in loop
// order). The segments are bucketed once in a square grid, so a query looks at the few segments
// of one cell: N queries cost O(N + N_nodes), not O(N N_nodes).

#include <vector>

#include "core/state.hpp"

namespace boidloop {

class LoopBand {
 public:
  LoopBand(const State& s, double band);

  /// True when (x, y) is closer than `band` to some segment of the loop.
  bool near(double x, double y) const;

 private:
  // A segment runs from (ax, ay) along (ex, ey); inv_e2 = 1/|e|^2 (0 if empty).
  struct Segment {
    double ax, ay, ex, ey, inv_e2;
  };
  double band_, x0_, y0_, inv_h_;
  int cols_ = 0, rows_ = 0;
  std::vector<int> first_;         // cell c holds segments_[first_[c] .. first_[c + 1])
  std::vector<Segment> segments_;  // a copy per cell that the segment's grown box covers
};

}  // namespace boidloop
