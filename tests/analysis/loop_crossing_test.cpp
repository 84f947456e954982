#include "analysis/loop_crossing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"

namespace boidloop {
namespace {

struct Polygon {
  std::vector<double> x, y;
  bool crosses() const { return find_loop_crossing(x, y).has_value(); }
};

Polygon curve(int n, double (*fx)(double), double (*fy)(double)) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    p.x.push_back(fx(t)), p.y.push_back(fy(t));
  }
  return p;
}

double cos_t(double t) {
  return std::cos(t);
}
double sin_t(double t) {
  return std::sin(t);
}
double half_sin_2t(double t) {
  return 0.5 * std::sin(2 * t);
}
// A kidney: r = 1 + 0.9 cos 2t, far from a circle but simple.
double kidney_x(double t) {
  return (1 + 0.9 * std::cos(2 * t)) * std::cos(t);
}
double kidney_y(double t) {
  return (1 + 0.9 * std::cos(2 * t)) * std::sin(t);
}

TEST(LoopCrossing, CirclesAndOtherSimpleLoopsDoNotCross) {
  for (const int n : {4, 5, 150, 2000}) {
    EXPECT_FALSE(curve(n, cos_t, sin_t).crosses()) << n << " nodes";
    EXPECT_FALSE(curve(n, kidney_x, kidney_y).crosses()) << n << " nodes";
  }
}

TEST(LoopCrossing, AFigureEightCrossesAtItsWaist) {
  // (cos t, sin(2t)/2) passes through the origin twice, at t = pi/2 and 3 pi/2; with an odd count
  // no node lies on it.
  for (const int n : {31, 151, 2001}) {
    const Polygon p = curve(n, cos_t, half_sin_2t);
    const auto c = find_loop_crossing(p.x, p.y);
    ASSERT_TRUE(c.has_value()) << n << " nodes";
    // The crossing segments are those about t = pi/2 and t = 3 pi/2.
    EXPECT_NEAR(c->first, n / 4.0, 1.0) << n;
    EXPECT_NEAR(c->second, 3 * n / 4.0, 1.0) << n;
  }
}

// A "W" whose middle tip, node 4 at (2, tip), comes down to the bottom edge y = 0.
Polygon w_shape(double tip) {
  return {{0, 4, 4, 3, 2, 1, 0}, {0, 0, 4, 4, tip, 4, 4}};
}

TEST(LoopCrossing, ATouchCountsAsACrossing) {
  EXPECT_FALSE(w_shape(0.5).crosses());
  EXPECT_TRUE(w_shape(0.0).crosses());  // the tip on the bottom edge
  EXPECT_TRUE(w_shape(-0.5).crosses());
  // Two nodes at one place: a loop pinched into two lobes that touch at the origin.
  const Polygon pinched{{0, -1, -1, 0, 1, 1}, {0, 1, -1, 0, -1, 1}};
  EXPECT_TRUE(pinched.crosses());
}

TEST(LoopCrossing, AdjacentSegmentsAreNotCompared) {
  // A square traced with a node in the middle of each side: consecutive segments are collinear
  // and share their nodes, which is no crossing.
  const Polygon square{{0, 1, 2, 2, 2, 1, 0, 0}, {0, 0, 0, 1, 2, 2, 2, 1}};
  EXPECT_FALSE(square.crosses());
  const Polygon triangle{{0, 1, 0}, {0, 0, 1}};
  EXPECT_FALSE(triangle.crosses());
}

TEST(LoopCrossing, SegmentsMeetIncludesTouchesAndCollinearOverlaps) {
  EXPECT_TRUE(segments_meet(0, 0, 2, 2, 0, 2, 2, 0));   // an X
  EXPECT_FALSE(segments_meet(0, 0, 1, 1, 0, 3, 3, 2));  // apart
  EXPECT_TRUE(segments_meet(0, 0, 2, 0, 1, 0, 1, 5));   // a T
  EXPECT_TRUE(segments_meet(0, 0, 2, 0, 1, 0, 3, 0));   // collinear, overlapping
  EXPECT_FALSE(segments_meet(0, 0, 1, 0, 2, 0, 3, 0));  // collinear, apart
}

// Random loops (a circle whose nodes are jittered by up to a spacing along it and 0.3 of the
// radius across it, which crosses itself now and then) agree with the comparison of every
// pair of segments.
TEST(LoopCrossing, TheGridAgreesWithAllPairs) {
  int crossed = 0, simple = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const int n = 20 + static_cast<int>(seed % 50);
    Polygon p;
    for (int k = 0; k < n; ++k) {
      const double th = 2 * std::numbers::pi * (k + 2 * rng::uniform(seed, k, 0) - 1) / n;
      const double r = 1 + 0.3 * (2 * rng::uniform(seed, k, 1) - 1);
      p.x.push_back(r * std::cos(th)), p.y.push_back(r * std::sin(th));
    }
    bool brute = false;
    for (int i = 0; i < n; ++i)
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;  // adjacent through node 0
        const int i1 = i + 1, j1 = (j + 1) % n;
        brute = brute ||
                segments_meet(p.x[i], p.y[i], p.x[i1], p.y[i1], p.x[j], p.y[j], p.x[j1], p.y[j1]);
      }
    EXPECT_EQ(p.crosses(), brute) << "seed " << seed;
    (brute ? crossed : simple) += 1;
  }
  EXPECT_GT(crossed, 20);  // both kinds were tried
  EXPECT_GT(simple, 20);
}

}  // namespace
}  // namespace boidloop
