#pragma once
// Whether the loop (the closed polygon of the nodes in loop order) crosses itself: the model has
// nothing that keeps its walls apart (unless d_self_repel is on), and a loop that has passed
// through itself, a figure eight, is no longer a boundary with an inside.

#include <optional>
#include <span>
#include <utility>

#include "core/state.hpp"

namespace boidloop {

/// The first pair (i, j), i < j, of segments of the closed polygon through (x[k], y[k]) that meet,
/// segment k running from node k to node k + 1 (the last back to node 0); nothing when the
/// polygon is simple. Adjacent segments, which share a node, are not compared. Segments that
/// only touch (a node on another segment, collinear segments that overlap, two nodes at one
/// place) count as meeting: the exact test on doubles cannot tell a touch from a crossing a
/// rounding away. The segments are bucketed in a uniform grid of cells about one segment long, so
/// the expected cost is O(N) for a loop whose segments have similar lengths; pairs are compared
/// only within a cell. "First" is in the grid's order, not the smallest i.
std::optional<std::pair<int, int>> find_loop_crossing(std::span<const double> x,
                                                      std::span<const double> y);

/// find_loop_crossing of the nodes of `s`, as a yes or no.
bool loop_crosses_itself(const State& s);

/// Whether the segments (a, b) and (c, d) share a point, touching included.
bool segments_meet(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                   double dy);

}  // namespace boidloop
