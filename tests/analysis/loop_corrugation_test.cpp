#include "analysis/loop_corrugation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace boidloop {
namespace {

// A circle of radius R about (cx, cy) with a ripple eps sin(m theta) on the nodes of the first
// quarter only.
State rippled_circle(int n, double eps, int m, double cx = 0.3, double cy = -0.2) {
  State s;
  s.resize(1, n);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * std::numbers::pi * i / n;
    const double r = 1 + (i < n / 4 ? eps * std::sin(m * th) : 0.0);
    s.nx[i] = cx + r * std::cos(th), s.ny[i] = cy + r * std::sin(th);
  }
  return s;
}

TEST(LoopCorrugation, ACircleHasNone) {
  for (double c : corrugation_by_arc(rippled_circle(160, 0.0, 30), 8, 8)) EXPECT_LT(c, 1e-12);
}

TEST(LoopCorrugation, AShortRippleShowsWhereItIsAndAnOvalDoesNot) {
  // Wavelength 2 pi/40 = 4 nodes, far shorter than the 17-node running mean: its rms,
  // eps/sqrt(2), stands in the first two of eight arcs (the first quarter), and nearly nothing
  // elsewhere (the centroid moves a little with the ripple, which the running mean takes out).
  const double eps = 1e-3;
  const auto c = corrugation_by_arc(rippled_circle(160, eps, 40), 8, 8);
  ASSERT_EQ(c.size(), 8u);
  for (int b = 0; b < 2; ++b) EXPECT_NEAR(c[b], eps / std::sqrt(2.0), 0.15 * eps) << b;
  for (int b = 3; b < 7; ++b) EXPECT_LT(c[b], 0.02 * eps) << b;
  // An oval (mode 2, amplitude 0.025) is the large-scale shape the running mean keeps: less
  // than a tenth of it is left.
  State oval = rippled_circle(160, 0.0, 40);
  for (int i = 0; i < 160; ++i) oval.nx[i] = 0.3 + 1.05 * (oval.nx[i] - 0.3);
  for (double x : corrugation_by_arc(oval, 8, 8)) EXPECT_LT(x, 0.1 * 0.025);
}

TEST(LoopCorrugation, RefusesBinsAndWindowsTheLoopCannotHold) {
  const State s = rippled_circle(20, 0.0, 2);
  EXPECT_THROW(corrugation_by_arc(s, 0, 2), std::invalid_argument);
  EXPECT_THROW(corrugation_by_arc(s, 21, 2), std::invalid_argument);
  EXPECT_THROW(corrugation_by_arc(s, 4, 10), std::invalid_argument);
  EXPECT_EQ(corrugation_by_arc(s, 20, 1).size(), 20u);
}

}  // namespace
}  // namespace boidloop
