#pragma once
// What the runs of one point say together: the fraction of each flock label with its 95 %
// interval (Wilson's score interval, which stays inside [0, 1] and is not empty at 0 or n of n),
// the label most runs have, and whether the starts disagree (bistable).

#include <string>
#include <vector>

#include "sweep/results.hpp"

namespace boidloop::sweep {

struct Interval {
  double lo = 0, hi = 0;
};

/// z of the two-sided 95 % normal interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson's score interval of a proportion, k successes in n trials (n >= 1):
/// (p + z²/2n ± z sqrt(p(1 - p)/n + z²/4n²)) / (1 + z²/n) with p = k/n.
Interval wilson_interval(int k, int n, double z = kZ95);

/// The label with the most runs; a tie joins the tied labels with '/' in the order of
/// kFlockLabels; "" without runs. `counts` is in the order of kFlockLabels.
std::string majority_label(const std::vector<int>& counts);

/// The columns that describe a row's point: point_runs, then frac_L, frac_L_lo and frac_L_hi for
/// each flock label L, then majority and bistable.
std::vector<std::string> point_columns();

/// Fills the point columns of every row from the completed rows of its point (the "flock" column;
/// the "start" column, where there is one, says which start a run is from). A point is bistable
/// when two of its starts have different majority labels. Points without a completed run get 0
/// runs and empty fractions. A start whose runs tie has no majority: it makes no point bistable.
void add_point_columns(std::vector<ResultRow>& rows);

}  // namespace boidloop::sweep
