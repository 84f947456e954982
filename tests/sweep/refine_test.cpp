// Refinement against labellers with known steps: every change of label bracketed within the
// factor, with at most ceil(log2(span / factor)) + 1 new points per row and change.

#include "sweep/refine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace boidloop::sweep {
namespace {

using Labeller = std::function<std::string(const std::vector<double>&)>;

struct Outcome {
  std::vector<LabelledPoint> points;
  int rounds = 0;
};

// The grid, then rounds of refinement until none adds a point; `label` stands in for the runs.
Outcome refine_fully(std::vector<std::vector<double>> grid, int axis, double factor,
                     const Labeller& label, double (*round_value)(double) = nullptr) {
  Outcome o;
  for (auto& v : grid) o.points.push_back({v, label(v)});
  for (;;) {
    const auto more = refine_round(o.points, axis, factor, round_value);
    if (more.empty()) return o;
    ++o.rounds;
    for (const auto& v : more) o.points.push_back({v, label(v)});
  }
}

// 8 values of d_align evenly in log from 0.01 to 3.3 (factor 2.29), as Fig. 2's grids.
std::vector<double> fig2_axis() {
  std::vector<double> x;
  for (int i = 0; i < 8; ++i) x.push_back(0.01 * std::pow(330.0, i / 7.0));
  return x;
}

// The tightest bracket of the change from `below` to another label along the row y.
std::pair<double, double> bracket(const Outcome& o, double y, double step) {
  double lo = 0, hi = 1e300;
  for (const auto& p : o.points) {
    if (p.values[0] != y) continue;
    if (p.values[1] < step) lo = std::max(lo, p.values[1]);
    if (p.values[1] >= step) hi = std::min(hi, p.values[1]);
  }
  return {lo, hi};
}

int points_in_row(const Outcome& o, double y) {
  int n = 0;
  for (const auto& p : o.points) n += p.values[0] == y;
  return n;
}

TEST(Refine, EveryStepIsBracketedWithinTheFactorInFewPoints) {
  // Rows y = 1, 2, 4, 8: gas below x = 0.04 / sqrt(y), bullet from 0.5 on, circulating between.
  const auto step = [](double y) { return 0.04 / std::sqrt(y); };
  const Labeller label = [&](const std::vector<double>& v) {
    return v[1] < step(v[0]) ? "gas" : v[1] < 0.5 ? "circulating" : "bullet";
  };
  std::vector<std::vector<double>> grid;
  for (double y : {1.0, 2.0, 4.0, 8.0})
    for (double x : fig2_axis()) grid.push_back({y, x});
  const double factor = 1.25, span = std::pow(330.0, 1 / 7.0);
  const Outcome o = refine_fully(grid, 1, factor, label);
  const int bound = static_cast<int>(std::ceil(std::log2(span / factor))) + 1;
  for (double y : {1.0, 2.0, 4.0, 8.0}) {
    for (double s : {step(y), 0.5}) {
      const auto [lo, hi] = bracket(o, y, s);
      EXPECT_LE(hi / lo, factor) << "y = " << y << ", step " << s;
      EXPECT_LT(lo, s);
      EXPECT_GE(hi, s);
    }
    EXPECT_LE(points_in_row(o, y) - 8, 2 * bound) << "y = " << y;  // two changes per row
  }
  EXPECT_GE(o.rounds, 2);
}

TEST(Refine, OneStepOverTheWholeRangeNeedsLogarithmicallyFewPoints) {
  const double step = 0.0123, factor = 1.1, span = 1000;
  const Labeller label = [&](const std::vector<double>& v) { return v[0] < step ? "a" : "b"; };
  const Outcome o = refine_fully({{0.001}, {1.0}}, 0, factor, label);
  const int extra = static_cast<int>(o.points.size()) - 2;
  EXPECT_LE(extra, static_cast<int>(std::ceil(std::log2(span / factor))) + 1);
  // Bisection in log halves ln(hi/lo) each time: ln 1000 / ln 1.1 = 72.5 needs 7 halvings.
  EXPECT_EQ(extra, 7);
  double lo = 0, hi = 1e300;
  for (const auto& p : o.points) {
    if (p.values[0] < step)
      lo = std::max(lo, p.values[0]);
    else
      hi = std::min(hi, p.values[0]);
  }
  EXPECT_LE(hi / lo, factor);
}

TEST(Refine, NothingToDoWhereNeighboursAgreeOrAreClose) {
  const std::vector<LabelledPoint> same{{{1.0}, "gas"}, {{2.0}, "gas"}, {{4.0}, "gas"}};
  EXPECT_TRUE(refine_round(same, 0, 1.25).empty());
  const std::vector<LabelledPoint> close{{{1.0}, "gas"}, {{1.2}, "bullet"}};
  EXPECT_TRUE(refine_round(close, 0, 1.25).empty());
  // A point without a completed run ends no bracket.
  const std::vector<LabelledPoint> missing{{{1.0}, "gas"}, {{4.0}, ""}, {{16.0}, "bullet"}};
  EXPECT_TRUE(refine_round(missing, 0, 1.25).empty());
}

TEST(Refine, NewPointsAreGeometricMeansInRowOrder) {
  // Rows given out of order along x; the row of y = 3 comes first, as its first point does.
  const std::vector<LabelledPoint> pts{{{3.0, 4.0}, "b"},
                                       {{3.0, 1.0}, "a"},
                                       {{5.0, 1.0}, "a"},
                                       {{5.0, 9.0}, "a"},
                                       {{5.0, 100.0}, "c"}};
  const auto more = refine_round(pts, 1, 1.25);
  ASSERT_EQ(more.size(), 2u);
  EXPECT_EQ(more[0], (std::vector<double>{3.0, 2.0}));
  EXPECT_EQ(more[1][0], 5.0);
  EXPECT_DOUBLE_EQ(more[1][1], 30.0);
}

TEST(Refine, BracketsNameTheLabelsOnEitherSide) {
  const std::vector<LabelledPoint> pts{{{7.0, 4.0}, "circulating"}, {{7.0, 1.0}, "gas"},
                                       {{7.0, 16.0}, "bullet"},     {{7.0, 64.0}, "bullet"},
                                       {{9.0, 1.0}, "gas"},         {{9.0, 4.0}, ""},
                                       {{9.0, 16.0}, "bullet"}};
  const auto b = brackets(pts, 1);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].row, std::vector<double>{7.0});
  EXPECT_EQ(b[0].lo, 1.0);
  EXPECT_EQ(b[0].hi, 4.0);
  EXPECT_EQ(b[0].below, "gas");
  EXPECT_EQ(b[0].above, "circulating");
  EXPECT_EQ(b[1].lo, 4.0);
  EXPECT_EQ(b[1].hi, 16.0);
  EXPECT_EQ(b[1].above, "bullet");
}

double round_half(double v) {
  return std::round(v);
}

TEST(Refine, IntegerKeysStopWhenNoIntegerIsLeftBetween) {
  const Labeller label = [](const std::vector<double>& v) { return v[0] < 7 ? "a" : "b"; };
  const Outcome o = refine_fully({{2.0}, {16.0}}, 0, 1.01, label, round_half);
  double lo = 0, hi = 1e9;
  for (const auto& p : o.points) {
    EXPECT_EQ(p.values[0], std::round(p.values[0]));
    if (p.values[0] < 7)
      lo = std::max(lo, p.values[0]);
    else
      hi = std::min(hi, p.values[0]);
  }
  EXPECT_EQ(lo, 6.0);
  EXPECT_EQ(hi, 7.0);
}

}  // namespace
}  // namespace boidloop::sweep
