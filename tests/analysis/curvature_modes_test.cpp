#include "analysis/curvature_modes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis_test_states.hpp"

namespace boidloop {
namespace {

using testing::pi;

State ring(const std::function<double(double)>& r, int n = 150) {
  State s;
  testing::set_ring(s, n, r);
  return s;
}

TEST(CurvatureModes, FindsTheCorrugationIndex) {
  for (int k : {3, 7, 16, 30}) {
    const CurvatureMode c =
        dominant_curvature_mode(ring([k](double th) { return 1 + 0.01 * std::cos(k * th); }));
    EXPECT_EQ(c.k, k);
  }
}

// r = R(1 + eps cos k theta) has curvature 1 + eps (k^2 - 1) cos k theta to first order, and
// nodes at equal angles are eps cos k theta farther apart where r is larger, so the turning angle
// per node is (2 pi / n)(1 + eps k^2 cos k theta): contrast eps k^2, less the loss of a second
// difference over n nodes, (sin(pi k/n) / (pi k/n))^2.
TEST(CurvatureModes, ContrastIsTheCurvatureAmplitudeOverTheMean) {
  const double eps = 0.002;
  for (int k : {4, 10}) {
    const CurvatureMode c =
        dominant_curvature_mode(ring([&](double th) { return 1 + eps * std::cos(k * th); }));
    const double x = pi * k / 150, expected = eps * k * k * std::pow(std::sin(x) / x, 2);
    EXPECT_NEAR(c.contrast, expected, 0.002 * expected) << "k = " << k;
  }
}

TEST(CurvatureModes, ShortCorrugationOutweighsALargerOval) {
  // An oval of 5 % and a k = 20 ripple of 0.5 %: the shape modes see the oval, the turning
  // angles the ripple (0.005 * 399 against 0.05 * 3).
  const CurvatureMode c = dominant_curvature_mode(
      ring([](double th) { return 1 + 0.05 * std::cos(2 * th) + 0.005 * std::cos(20 * th); }));
  EXPECT_EQ(c.k, 20);
}

TEST(CurvatureModes, CircleIsSmoothAndClockwiseLoopsAgree) {
  const CurvatureMode circle = dominant_curvature_mode(testing::circle());
  EXPECT_LT(circle.contrast, 1e-9);
  State s = ring([](double th) { return 1 + 0.01 * std::cos(9 * th); });
  const CurvatureMode ccw = dominant_curvature_mode(s);
  std::reverse(s.nx.begin(), s.nx.end());
  std::reverse(s.ny.begin(), s.ny.end());
  const CurvatureMode cw = dominant_curvature_mode(s);
  EXPECT_EQ(cw.k, ccw.k);
  EXPECT_NEAR(cw.contrast, ccw.contrast, 1e-12);
}

TEST(CurvatureModes, BandIsRespected) {
  const State s = ring([](double th) { return 1 + 0.01 * std::cos(30 * th); });
  EXPECT_LT(dominant_curvature_mode(s, 2, 20).k, 21);
  EXPECT_EQ(dominant_curvature_mode(State{}).k, 0);
}

}  // namespace
}  // namespace boidloop
