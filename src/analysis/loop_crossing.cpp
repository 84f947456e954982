#include "analysis/loop_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/norm.hpp"

namespace boidloop {

namespace {

// The sign of the cross product (b - a) x (c - a): > 0 when c lies left of a -> b.
int orientation(double ax, double ay, double bx, double by, double cx, double cy) {
  const double v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return (v > 0) - (v < 0);
}

// Whether c, collinear with a and b, lies within their bounding box (so on the segment).
bool within_box(double ax, double ay, double bx, double by, double cx, double cy) {
  return std::min(ax, bx) <= cx && cx <= std::max(ax, bx) && std::min(ay, by) <= cy &&
         cy <= std::max(ay, by);
}

// Whether segments i and j of a loop of n share a node.
bool adjacent(int i, int j, int n) {
  const int k = std::abs(i - j);
  return k <= 1 || k == n - 1;
}

}  // namespace

bool segments_meet(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                   double dy) {
  const int o1 = orientation(cx, cy, dx, dy, ax, ay), o2 = orientation(cx, cy, dx, dy, bx, by);
  const int o3 = orientation(ax, ay, bx, by, cx, cy), o4 = orientation(ax, ay, bx, by, dx, dy);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // a proper crossing
  // A touch: an end point on the other segment (collinear overlaps are such ends too).
  return (o1 == 0 && within_box(cx, cy, dx, dy, ax, ay)) ||
         (o2 == 0 && within_box(cx, cy, dx, dy, bx, by)) ||
         (o3 == 0 && within_box(ax, ay, bx, by, cx, cy)) ||
         (o4 == 0 && within_box(ax, ay, bx, by, dx, dy));
}

std::optional<std::pair<int, int>> find_loop_crossing(std::span<const double> x,
                                                      std::span<const double> y) {
  const int n = static_cast<int>(x.size());
  if (n < 4) return std::nullopt;  // a triangle's segments are all adjacent
  const auto [xlo, xhi] = std::minmax_element(x.begin(), x.end());
  const auto [ylo, yhi] = std::minmax_element(y.begin(), y.end());
  const double x0 = *xlo, y0 = *ylo, w = *xhi - x0, h = *yhi - y0;
  if (!std::isfinite(w) || !std::isfinite(h)) return std::nullopt;
  double length = 0;
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    length += norm(x[j] - x[i], y[j] - y[i]);
  }
  // Cells of the mean segment length, at most about 4 n of them: each segment covers a few cells
  // and each cell holds a few segments.
  const double cell = std::max({length / n, std::sqrt(w * h / (4.0 * n)), 1e-300});
  const int cols = static_cast<int>(std::min(w / cell, 4.0 * n)) + 1;
  const int rows = static_cast<int>(std::min(h / cell, 4.0 * n)) + 1;
  const double inv = 1 / cell;
  const auto col_of = [&](double v) {
    return std::min(static_cast<int>((v - x0) * inv), cols - 1);
  };
  const auto row_of = [&](double v) {
    return std::min(static_cast<int>((v - y0) * inv), rows - 1);
  };
  // Segment k's cells are those of its bounding box; a counting sort lists them cell by cell.
  std::vector<int> box(4 * static_cast<std::size_t>(n));
  std::vector<int> start(static_cast<std::size_t>(cols) * rows + 1, 0);
  for (int k = 0; k < n; ++k) {
    const int j = k + 1 == n ? 0 : k + 1;
    int* b = &box[4 * static_cast<std::size_t>(k)];
    b[0] = col_of(std::min(x[k], x[j])), b[1] = col_of(std::max(x[k], x[j]));
    b[2] = row_of(std::min(y[k], y[j])), b[3] = row_of(std::max(y[k], y[j]));
    for (int r = b[2]; r <= b[3]; ++r)
      for (int c = b[0]; c <= b[1]; ++c) ++start[static_cast<std::size_t>(r) * cols + c + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> seg(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < n; ++k) {
    const int* b = &box[4 * static_cast<std::size_t>(k)];
    for (int r = b[2]; r <= b[3]; ++r)
      for (int c = b[0]; c <= b[1]; ++c) seg[fill[static_cast<std::size_t>(r) * cols + c]++] = k;
  }
  // Two segments that meet share a point, so a cell that both boxes cover.
  for (std::size_t c = 0; c + 1 < start.size(); ++c)
    for (int p = start[c]; p < start[c + 1]; ++p)
      for (int q = p + 1; q < start[c + 1]; ++q) {
        const int i = std::min(seg[p], seg[q]), j = std::max(seg[p], seg[q]);
        if (adjacent(i, j, n)) continue;
        const int i1 = i + 1, j1 = j + 1 == n ? 0 : j + 1;
        if (segments_meet(x[i], y[i], x[i1], y[i1], x[j], y[j], x[j1], y[j1])) return {{i, j}};
      }
  return std::nullopt;
}

bool loop_crosses_itself(const State& s) {
  return find_loop_crossing(s.nx, s.ny).has_value();
}

}  // namespace boidloop
