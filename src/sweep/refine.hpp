#pragma once
// Adaptive refinement of a sweep along one varied key: after the grid, each row (the points that
// share every other varied value) is bisected in log between neighbouring points whose majority
// labels differ, round after round, until every change of label is bracketed within a factor.
// The new points follow from the labels alone, so a resumed sweep finds the same ones again.

#include <string>
#include <vector>

namespace boidloop::sweep {

/// [sweep] refine = { key = "d_align", until_factor = 1.25 }
struct RefineSpec {
  std::string key;  // a varied key with positive values; empty: no refinement
  double until_factor = 1.25;
  bool on() const { return !key.empty(); }
};

/// A point as refinement sees it: its values of the varied keys (file order) and its majority
/// label ("" when it has no completed run).
struct LabelledPoint {
  std::vector<double> values;
  std::string majority;
};

/// A change of label between two neighbouring points of a row along the refined key.
struct Bracket {
  std::vector<double> row;   // the other varied values (file order, the refined key left out)
  double lo = 0, hi = 0;     // the neighbours' values of the refined key, lo < hi
  std::string below, above;  // their majority labels
};

/// Every change of label along key `axis` (an index into values), row by row in the order of
/// each row's first point, in increasing order along the key; a point without a label is the
/// end of no bracket.
std::vector<Bracket> brackets(const std::vector<LabelledPoint>& points, int axis);

/// The points to add in the next round: for each row (in the order of its first point), the
/// geometric means of the neighbours along key `axis` (an index into values) whose labels
/// differ and whose ratio exceeds the factor, in increasing order. A point without a label ends
/// no bracket. `round_value` rounds a new value as the key's type needs (integers), and a value
/// that rounds onto an existing one is not added.
std::vector<std::vector<double>> refine_round(const std::vector<LabelledPoint>& points, int axis,
                                              double until_factor,
                                              double (*round_value)(double) = nullptr);

}  // namespace boidloop::sweep
